#!/usr/bin/env python3
# convergence.py A B: for two tolerance_study.sh folders (e.g. OUT/adams_moulton-1e-6 and
# OUT/adams_moulton-1e-7), the median crash calls of each and, per peak of summary.json (peaks,
# restraint.peak_tension_N, injury; times and filter classes left out, as in
# tests/sim/convergence_test.cpp), the difference of A's median from B's median and the worst
# of A's runs from B's median, largest first.
import json, os, statistics as st, sys

def collect(j, path, out):
    if isinstance(j, dict):
        for k, v in j.items():
            if k not in ('cfc', 'dri_cfc') and not k.endswith('_s'):
                collect(v, path + '/' + k, out)
    elif isinstance(j, (int, float)) and not isinstance(j, bool):
        out[path] = float(j)

def runs(d):
    rs = []
    for k in sorted(os.listdir(d), key=int):
        f = os.path.join(d, k, 'o', 'summary.json')
        if os.path.exists(f):
            s = json.load(open(f)); p = {}
            collect(s['peaks'], '/peaks', p)
            collect(s['restraint']['peak_tension_N'], '/restraint/peak_tension_N', p)
            collect(s['injury'], '/injury', p)
            rs.append((s['solver']['rhs_evaluations'], p))
    return rs

def rel(x, y):
    s = max(abs(x), abs(y)); return abs(x - y) / s if s else 0.0

A, B = runs(sys.argv[1]), runs(sys.argv[2])
keys = [k for k in A[0][1] if all(k in r[1] for r in A + B)]
mA = {k: st.median(r[1][k] for r in A) for k in keys}
mB = {k: st.median(r[1][k] for r in B) for k in keys}
print('crash calls: A %d, B %d (medians of %d and %d runs)' % (st.median(r[0] for r in A), st.median(r[0] for r in B), len(A), len(B)))
rows = sorted(((max(rel(r[1][k], mB[k]) for r in A), rel(mA[k], mB[k]), k) for k in keys), reverse=True)
for worst, med, k in rows[:int(sys.argv[3]) if len(sys.argv) > 3 else 10]:
    print('%-44s median %.2f %%  worst run %.2f %%' % (k, 100 * med, 100 * worst))
