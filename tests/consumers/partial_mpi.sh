#!/bin/sh
# consumers_partial_mpi: configure with an Open MPI wrapper whose header
# folder is missing (openmpi-bin installed without libopenmpi-dev).  The
# configure must succeed, skip the LIGGGHTS host with a message naming the
# package, and keep the library.   partial_mpi.sh SOURCE-DIR WORKDIR
set -u
src=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
# the wrapper: Open MPI's answers, with the include folders of a missing package
cat > "$work/mpicxx" <<'EOS'
#!/bin/sh
case "$1" in
  -showme:incdirs) echo "/nonexistent/openmpi/include /nonexistent/openmpi/include/openmpi"; exit 0;;
  -showme:compile) echo "-I/nonexistent/openmpi/include -I/nonexistent/openmpi/include/openmpi"; exit 0;;
  -showme:link) echo "-lmpi"; exit 0;;
  -showme*) echo "c++ -I/nonexistent/openmpi/include -lmpi"; exit 0;;
esac
exec c++ -I/nonexistent/openmpi/include "$@"
EOS
chmod +x "$work/mpicxx"
if ! cmake -S "$src" -B "$work/build" -DMPI_CXX_COMPILER="$work/mpicxx" > "$work/configure.log" 2>&1; then
  tail -20 "$work/configure.log"
  echo "partial_mpi: FAILED: the configure stopped"
  exit 1
fi
if ! grep -q "LIGGGHTS host: not built (.*no mpi.h in /nonexistent/openmpi/include.*libopenmpi-dev)" "$work/configure.log"; then
  grep "LIGGGHTS host" "$work/configure.log"
  echo "partial_mpi: FAILED: no message naming libopenmpi-dev"
  exit 1
fi
if ! grep -q "eggcontact_static" "$work/build/Makefile"; then
  echo "partial_mpi: FAILED: the library's targets are missing"
  exit 1
fi
echo "partial_mpi: ok: $(grep 'LIGGGHTS host' "$work/configure.log" | sed 's/^-- //')"
