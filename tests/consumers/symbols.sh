#!/bin/sh
# The shared library exports the public egg_ functions and the Fortran
# module's own procedures, and nothing else (no C++, no GSL).
#   symbols.sh LIBRARY
set -eu
extra=$(nm -D --defined-only "$1" | awk '{print $3}' | grep -v -e '^egg_' -e '^__eggcontact_MOD_' || true)
if [ -n "$extra" ]; then
  echo "symbols: exported beyond the public API:"
  echo "$extra"
  exit 1
fi
count=$(nm -D --defined-only "$1" | awk '{print $3}' | grep -c '^egg_')
echo "symbols: $count egg_ functions exported, nothing else"
[ "$count" -ge 9 ]
