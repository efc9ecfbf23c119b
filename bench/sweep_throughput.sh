#!/usr/bin/env bash
# Sweep throughput (issue 10): the 200-run Latin-hypercube sweep cases/cami-sled-sweep.yaml with
# -j 1 and -j 2 (and, if mpirun is there, 3 MPI ranks = 2 workers), wall time of each, the -j 2 /
# -j 1 throughput ratio (target >= 1.8 on 2 cores) and a byte comparison of the three sweep.csv.
# A wall-clock measurement of whole sweeps, so it is a script, not a timed test; run it on a
# quiet machine:  bash bench/sweep_throughput.sh [build/seatsim] [SWEEP.yaml]
set -euo pipefail
seatsim=${1:-build/seatsim}
spec=${2:-cases/cami-sled-sweep.yaml}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
wall() {  # wall seconds of a command
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null || { echo "failed ($?): $*" >&2; return 1; }
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
load0=$(cut -d' ' -f1-3 /proc/loadavg)
t1=$(wall "$seatsim" sweep "$spec" -j 1 -q -o "$work/j1") || exit 1
t2=$(wall "$seatsim" sweep "$spec" -j 2 -q -o "$work/j2") || exit 1
runs=$(($(wc -l < "$work/j1/sweep.csv") - 1))
printf 'runs: %d, load average before: %s\n-j 1: %.1f s (%.3f s per run)\n-j 2: %.1f s (%.3f s per run)\nthroughput -j 2 / -j 1: %.2f\n' \
  "$runs" "$load0" "$t1" "$(echo "$t1 / $runs" | bc -l)" "$t2" "$(echo "$t2 / $runs" | bc -l)" "$(echo "$t1 / $t2" | bc -l)"
cmp "$work/j1/sweep.csv" "$work/j2/sweep.csv" && echo "sweep.csv -j 1 and -j 2: identical"
if command -v mpirun > /dev/null; then
  tm=$(wall mpirun --oversubscribe --allow-run-as-root -np 3 "$seatsim" sweep "$spec" --mpi -q -o "$work/mpi") || exit 1
  printf 'mpirun -np 3 (2 workers): %.1f s\n' "$tm"
  cmp "$work/j1/sweep.csv" "$work/mpi/sweep.csv" && echo "sweep.csv -j 1 and 3 MPI ranks: identical"
fi
