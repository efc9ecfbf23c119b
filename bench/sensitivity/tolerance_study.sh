#!/bin/bash
# tolerance_study.sh BIN CASE INTEGRATOR OUT N R1 [R2 ...]: N runs of CASE per tolerance R with
# rtol = R (1 + k 1e-9), atol = rtol / 100, k = 1..N (the round-off lottery of
# docs/validation.md "Session 14"), written to OUT/INTEGRATOR-R/k/{c.yaml,o/}. Compare two such
# folders with convergence.py. Not part of the build.
set -e
BIN=$1; CASE=$2; INTEG=$3; OUT=$4; N=$5; shift 5
for R in "$@"; do
  for k in $(seq 1 "$N"); do
    d=$OUT/$INTEG-$R/$k; mkdir -p "$d"
    python3 - "$CASE" "$d/c.yaml" "$R" "$k" "$INTEG" <<'PY'
import re, sys
src, dst, R, k, integ = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
r = R * (1 + k * 1e-9)
out = []
for line in open(src).read().split('\n'):
    if re.match(r'^  (integrator|tolerance):', line):
        continue
    out.append(line)
    if line.startswith('simulation:'):
        out += ['  integrator: %s' % integ, '  tolerance: {relative: %r, absolute: %r}' % (r, r / 100)]
open(dst, 'w').write('\n'.join(out))
PY
    "$BIN" run "$d/c.yaml" --quiet -o "$d/o" > "$d/log" 2>&1 || echo "FAIL $d"
  done
done
