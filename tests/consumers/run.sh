#!/bin/sh
# Build and run programs against an installed tree the three ways users do,
# with the README's link lines (rpath included): CMake find_package,
# pkg-config, and gfortran with the installed module.
#   run.sh PREFIX SOURCE_DIR
set -eu
prefix=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
libdir=$(dirname "$(find "$prefix" -name 'libeggcontact.so' | head -n 1)")
# no LD_LIBRARY_PATH: the programs find the library by the rpath of the
# README's own link lines

# 1. CMake: find_package(eggcontact), shared and static targets
cmake -S "$src/tests/consumers/cmake" -B "$tmp/cmake" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$tmp/cmake" >/dev/null
"$tmp/cmake/consumer"
"$tmp/cmake/consumer_static"

# 2. pkg-config
export PKG_CONFIG_PATH="$libdir/pkgconfig"
cc "$src/tests/consumers/consumer.c" $(pkg-config --cflags --libs eggcontact) \
    -Wl,-rpath,"$(pkg-config --variable=libdir eggcontact)" -o "$tmp/consumer_pc"
"$tmp/consumer_pc"
# a C program needs neither the Fortran library nor its runtime
if readelf -d "$tmp/consumer_pc" | grep -q -e 'NEEDED.*fortran'; then
  echo "consumers: a C program needs a Fortran library:"; readelf -d "$tmp/consumer_pc" | grep NEEDED; exit 1
fi

# 3. Fortran: the installed module and library, nothing else
if [ -f "$prefix/include/eggcontact.mod" ]; then
  gfortran -I"$prefix/include" "$src/tests/consumers/consumer.f90" -L"$libdir" -Wl,-rpath,"$libdir" \
      -leggcontact_fortran -leggcontact -o "$tmp/consumer_f"
  "$tmp/consumer_f"
  # the link line of before 1.0, -leggcontact alone (the linker script)
  gfortran -I"$prefix/include" "$src/tests/consumers/consumer.f90" -L"$libdir" -Wl,-rpath,"$libdir" -leggcontact \
      -o "$tmp/consumer_f_old"
  "$tmp/consumer_f_old"
  # pkg-config's, and CMake's target (built with the C consumers above)
  gfortran "$src/tests/consumers/consumer.f90" $(pkg-config --cflags --libs eggcontact-fortran) \
      -Wl,-rpath,"$libdir" -o "$tmp/consumer_f_pc"
  "$tmp/consumer_f_pc"
  "$tmp/cmake/consumer_f"
  # and the legacy-style example
  gfortran -I"$prefix/include" "$src/examples/fortran/pairforce.f" "$src/examples/fortran/settle.f90" \
      -L"$libdir" -Wl,-rpath,"$libdir" -leggcontact -o "$tmp/settle"
  "$tmp/settle" > "$tmp/settle.log"
  head -n 3 "$tmp/settle.log"
  # the module built from its installed source, as for another compiler
  mkdir "$tmp/own"
  (cd "$tmp/own" && gfortran -c "$prefix/share/eggcontact/fortran/eggcontact.f90")
  gfortran -I"$tmp/own" "$src/tests/consumers/consumer.f90" "$tmp/own/eggcontact.o" -L"$libdir" -Wl,-rpath,"$libdir" \
      -leggcontact -o "$tmp/consumer_own"
  "$tmp/consumer_own"
fi
echo "consumers: all built and ran against $prefix"
