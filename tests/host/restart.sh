#!/bin/sh
# host_restart_N: tests/host/restart.in on N ranks, once whole (writing a
# restart file mid-shear, springs stretched) and once continued from that
# file in a new process: the final positions, velocities, spins and angles
# must be the same to the bit (%.17g), and some egg must hold springs at the split.
#   restart.sh LIGGGHTS-EGG SOURCE-DIR WORKDIR RANKS
set -u
exe=$1
src=$2
ranks=$4
mkdir -p "$3" && cd "$3" || exit 1
rm -f split.restart end0.dump end1.dump
for resume in 0 1; do
  mpirun --oversubscribe -np "$ranks" "$exe" -in "$src/tests/host/restart.in" -var resume $resume -var dir . \
    -log log$resume.liggghts -screen none > out$resume.txt 2>&1 || { echo "host_restart: the run (resume $resume) failed"; grep -h ERROR log$resume.liggghts out$resume.txt; exit 1; }
done
springs=$(sed -n 's/^SPLIT springs per egg at most \([0-9]*\).*/\1/p' log0.liggghts)
eggs=$(awk 'f { n++ } /^ITEM: ATOMS/ { f = 1 } END { print n + 0 }' end0.dump)
if [ "${springs:-0}" -gt 0 ] && [ "$eggs" -gt 100 ] && cmp -s end0.dump end1.dump; then
  echo "host_restart: $eggs eggs on $ranks rank(s), split mid-shear with up to $springs springs on one egg: the continued run equals the whole one to the bit"
  exit 0
fi
echo "host_restart: FAILED ($eggs eggs, springs at the split: ${springs:-none}); first differences:"
diff end0.dump end1.dump | head -6
exit 1
