#!/bin/sh
# The built library against the stored ABI baseline (abi/libeggcontact.abi,
# written by libabigail's abidw): any incompatible change fails.  Changing the
# baseline is a deliberate commit with a version bump: abi/update-baseline.
#   abi.sh LIBRARY SOURCE_DIR
set -u
command -v abidiff >/dev/null || { echo "abi: abidiff not found (Debian abigail-tools)"; exit 77; }
out=$(abidiff --headers-dir2 "$2/include" "$2/abi/libeggcontact.abi" "$1")
rc=$?
echo "$out"
# abidiff's exit code is a bit field: 1 error, 2 usage, 4 an ABI change
# (struct sizes and offsets among them), 8 a change known to break callers.
# Any of them fails: an intended change (even a compatible addition) comes
# with a new baseline, deliberately.
if [ "$rc" -ne 0 ]; then
  echo "abi: differs from the baseline (abidiff exit $rc); if intended, bump the version and run abi/update-baseline"
  exit 1
fi
echo "abi: identical to the baseline"
