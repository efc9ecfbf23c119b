#!/bin/bash
# phase_times.sh BIN [N] [CASE]: the medians over N runs (default 15) of a whole `seatsim run`'s
# phases, from the SEATSIM_STAMP timestamps of diagnostics.patch (stderr): process start to main
# (exec, dynamic loading, static initialisers), CLI set-up, load_case, compile_model,
# run_simulation, write_outputs, the summary print and the exit. One core (taskset -c 0).
set -e
BIN=$1; N=${2:-15}; CASE=${3:-cases/cami-sled.yaml}
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
for i in $(seq "$N"); do
  t0=${EPOCHREALTIME/./}
  SEATSIM_STAMP=1 taskset -c 0 "$BIN" run "$CASE" --quiet -o "$out/o" 2> "$out/st" > /dev/null
  t1=${EPOCHREALTIME/./}
  echo "exec $t0"; grep '^STAMP' "$out/st"; echo "end $t1"
done | python3 -c '
import collections, statistics as st, sys
runs, cur = [], []
for l in sys.stdin:
    f = l.split()
    if f[0] == "exec": cur = [("exec", int(f[1]))]
    elif f[0] == "STAMP": cur.append((f[1], int(f[2])))
    elif f[0] == "end": cur.append(("end", int(f[1]))); runs.append(cur)
d = collections.OrderedDict()
for r in runs:
    for (a, ta), (b, tb) in zip(r, r[1:]): d.setdefault(a + " -> " + b, []).append((tb - ta) / 1000)
    d.setdefault("total", []).append((r[-1][1] - r[0][1]) / 1000)
for k, v in d.items(): print("%-28s median %6.2f ms" % (k, st.median(v)))'
