#!/usr/bin/env python3
# error_terms.py DUMP [N]: stderr of a run with SEATSIM_ERR_DUMP=1 (diagnostics.patch; either
# integrator). Per 10 ms window of the crash: its attempts, how many were rejected, and the N
# (default 4) state components most often the largest term of the error norm, by name. The
# names follow the state layout of src/sim/sim_data.hpp: q (36: pelvis position and quaternion,
# then each joint's quaternion or hinge angle), v (29: the pelvis's 6, then each joint's rates),
# the absorber's stroke and rate, then the belt slides (3 per section: lap left, lap right,
# shoulder, right shoulder strap) and the latch plate's 3.
import collections, sys
SEGMENTS = ["pelvis", "chest", "neck", "head", "upper_arm_l", "upper_arm_r", "forearm_l", "forearm_r",
            "thigh_l", "thigh_r", "leg_l", "leg_r"]
Q_INDEX = [0, 7, 11, 12, 16, 20, 24, 25, 26, 30, 34, 35]  # occupant_model.hpp kSegmentLayout
V_INDEX = [0, 6, 9, 10, 13, 16, 19, 20, 21, 24, 27, 28]
SECTIONS = ["lap_left", "lap_right", "shoulder", "shoulder_right"]
def name(i):
    if i < 36:
        s = max(k for k in range(12) if Q_INDEX[k] <= i); return "q %s[%d]" % (SEGMENTS[s], i - Q_INDEX[s])
    if i < 65:
        j = i - 36; s = max(k for k in range(12) if V_INDEX[k] <= j); return "v %s[%d]" % (SEGMENTS[s], j - V_INDEX[s])
    if i < 67: return "absorber " + ("stroke" if i == 65 else "rate")
    j = i - 67
    return "slide %s[%d]" % (SECTIONS[j // 3], j % 3) if j < 12 else "slide latch_plate[%d]" % (j - 12)
n = int(sys.argv[2]) if len(sys.argv) > 2 else 4
lead = collections.defaultdict(collections.Counter)
rejected = collections.Counter()
for l in open(sys.argv[1]):
    if not l.startswith('ERR'): continue
    p = l.split(); t, err = float(p[1]), float(p[3])
    if t < 0: continue  # the settle
    w = int(t * 100 + 1e-9)
    terms = [x for x in p[4:] if x.count(':') == 2]
    lead[w][name(int(terms[0].split(':')[0]))] += 1
    rejected[w] += err > 1.0
for w in sorted(lead):
    total = sum(lead[w].values())
    top = ", ".join("%s %d" % kv for kv in lead[w].most_common(n))
    print("%3d-%3d ms  attempts %4d  rejected %3d  largest term: %s" % (10 * w, 10 * w + 10, total, rejected[w], top))
