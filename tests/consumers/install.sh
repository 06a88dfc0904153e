#!/bin/sh
# The two installs give one tree: `cmake --install` of the CMake build and
# plain `make install` from the sources into two prefixes (the plain build
# in its own directory, build/, which `make demo` fills: reused when it is
# up to date, not built a third time),
# the same files and links, the same text files to the byte (the CMake
# package, the pkg-config file, the header), and every consumer builds and
# runs against each (run.sh).
#   install.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/cmake" >/dev/null
make -s -C "$src" -j 2 BUILD="$src/build" PREFIX="$tmp/make" install >/dev/null 2>"$tmp/make.log" || {
  cat "$tmp/make.log"; exit 1; }
(cd "$tmp/cmake" && find . | sort) > "$tmp/cmake.list"
(cd "$tmp/make" && find . | sort) > "$tmp/make.list"
if ! diff "$tmp/cmake.list" "$tmp/make.list"; then
  echo "install: the two trees hold different files (< cmake --install, > make install)"
  exit 1
fi
for f in $(cd "$tmp/cmake" && find . -name '*.cmake' -o -name '*.pc' -o -name '*.h'); do
  cmp "$tmp/cmake/$f" "$tmp/make/$f" || { echo "install: $f differs"; diff "$tmp/cmake/$f" "$tmp/make/$f"; exit 1; }
done
for f in $(cd "$tmp/cmake" && find . -type l); do
  [ "$(readlink "$tmp/cmake/$f")" = "$(readlink "$tmp/make/$f")" ] || { echo "install: link $f differs"; exit 1; }
done
echo "install: the same tree both ways ($(wc -l < "$tmp/cmake.list") entries)"
sh "$src/tests/consumers/run.sh" "$tmp/cmake" "$src"
sh "$src/tests/consumers/run.sh" "$tmp/make" "$src"
