#!/bin/sh
# The shared libraries export their public names and nothing else (no C++,
# no GSL): the C library its egg_ functions, the Fortran one its module's
# procedures; and the C library needs no Fortran runtime.
#   symbols.sh C-LIBRARY [FORTRAN-LIBRARY]
set -eu
only() {  # LIBRARY PREFIX: every exported symbol starts with PREFIX
  extra=$(nm -D --defined-only "$1" | awk '{print $3}' | grep -v -e "^$2" || true)
  if [ -n "$extra" ]; then
    echo "symbols: $1 exports beyond its public names ($2...):"
    echo "$extra"
    exit 1
  fi
}
only "$1" egg_
count=$(nm -D --defined-only "$1" | awk '{print $3}' | grep -c '^egg_')
echo "symbols: $count egg_ functions exported by the C library, nothing else"
[ "$count" -ge 9 ]
if readelf -d "$1" | grep -q 'NEEDED.*libgfortran'; then
  echo "symbols: the C library needs the Fortran runtime"
  exit 1
fi
echo "symbols: the C library needs no Fortran runtime ($(readelf -d "$1" | grep -c NEEDED) libraries: $(readelf -d "$1" | sed -n 's/.*NEEDED.*\[\(.*\)\]/\1/p' | tr '\n' ' '))"
if [ $# -ge 2 ]; then
  only "$2" __eggcontact_MOD_
  echo "symbols: $(nm -D --defined-only "$2" | grep -c __eggcontact_MOD_) module procedures exported by the Fortran library, nothing else"
fi
