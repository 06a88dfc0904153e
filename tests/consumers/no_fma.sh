#!/bin/sh
# No fused multiply-add anywhere in the library: -ffp-contract=off keeps them
# out of scalar code, but GCC 12's SLP vectorizer still fuses a pair like
# (a*b + c*d, a*d - c*b) into vfmaddsub/vfmsubadd, which rounds once where
# the baseline clone rounds twice (a refactoring of src/query.cpp once made
# frame_between do so, and every contact's last bits differed between the
# clones).  What fixed it there: writing the pair so that both lanes add,
# x + y * -z for x - y * z, the same IEEE result.
#   no_fma.sh LIBRARY [OBJDUMP]
set -eu
objdump=${2:-objdump}
command -v "$objdump" >/dev/null || { echo "no_fma: no objdump, skipped"; exit 77; }
found=$("$objdump" -d --no-show-raw-insn "$1" | grep -E '[[:space:]]v?f(n)?m(add|sub|addsub|subadd)[0-9]*[ps][sd][[:space:]]' || true)
if [ -n "$found" ]; then
  echo "no_fma: fused multiply-add instructions in $1:"
  echo "$found" | head -20
  exit 1
fi
echo "no_fma: no fused multiply-add in $1 ($("$objdump" -d "$1" | grep -c '^ ') instructions)"
