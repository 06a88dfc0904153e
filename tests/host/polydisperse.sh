#!/bin/sh
# host_polydisperse: examples/liggghts/polydisperse.in (an egg among eggs and
# discs ten times smaller, settling) on 2 ranks: no error, no egg lost, at
# rest at the end (kinetic energy at most 1e-2 of its peak), and some egg
# holding more than 16 springs (the cap this release removed).
#   polydisperse.sh LIGGGHTS-EGG SOURCE-DIR WORKDIR
set -u
exe=$1
src=$2
mkdir -p "$3" && cd "$3" || exit 1
mpirun --oversubscribe -np 2 "$exe" -in "$src/examples/liggghts/polydisperse.in" -log log.liggghts -screen none \
  > out.txt 2>&1
status=$?
awk -v status=$status '
  /^ *Step +Atoms/ { run++; next }
  run == 2 && $1 ~ /^[0-9]+$/ && NF == 6 {
    if (n0 == "") n0 = $2
    n = $2; ke = $3; if (ke > peak) peak = ke; if ($6 > most) most = $6; last = $1
  }
  /^ERROR/ && err == "" { err = $0 }
  END {
    ok = status == 0 && n == n0 && peak > 0 && ke <= 1e-2 * peak && most > 16
    printf "host_polydisperse: %d eggs (size ratio 10) on 2 ranks, %d steps: eggs at the end %d; kinetic energy end / peak %.2e (at most 1e-2); most springs on one egg %d (more than 16); exit %d\n",
           n0, last, n, (peak > 0 ? ke / peak : 0), most, status
    if (err != "") print "  " err
    print ok ? "host_polydisperse: ok" : "host_polydisperse: FAILED"
    exit !ok
  }' log.liggghts
