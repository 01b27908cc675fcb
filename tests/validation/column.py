#!/usr/bin/env python3
# column.py CASE --width A : a collapsing 2D water column (height 2A at the back wall x = 0) per written time: the
# surge front Z = x_front / A against T = t sqrt(2 g / A), the back-wall gap (the nearest fluid particle's distance
# from x = 0, in dp) and the water height at the back wall (the highest fluid particle within 2 dp of it, / 2A).
# The front is compared with Martin & Moyce (1952, Phil. Trans. R. Soc. A 244, 312-324), their n^2 = 2 column,
# as tabulated in TrixiParticles.jl's validation/dam_break_2d/exp_surge_front.csv (time = T, surge_front = Z).
import argparse, os, re, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "python"))
import sphState

MARTIN_MOYCE = [(0.43012, 1.10782), (0.61418, 1.218), (0.79556, 1.43732), (0.97016, 1.67128), (1.13698, 1.89286),
                (1.29153, 2.10882), (1.44156, 2.33378), (1.62065, 2.56436), (1.75728, 2.78708), (1.92861, 3.00078)]

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--width", type=float, required=True)
ap.add_argument("--csv")
a = ap.parse_args()
dp = float(re.search(r"^dp\s+([-+0-9.eE]+);", open(os.path.join(a.case, "constant", "particleProperties")).read(), re.M).group(1))
rows = ["time,T,front_Z,back_gap_dp,back_height_over_2A"]
T, Z = [], []
worstGap = 0
for _, d in sphState.timeDirectories(a.case):
    s = sphState.read(os.path.join(d, sphState.fileName))
    x, y = s.position[:, 0], s.position[:, 1]
    # The front: the furthest particle with at least two others within 2 dp of it (a lone droplet is not the front).
    order = np.argsort(-x)
    front = x[order[0]]
    for i in order[:50]:
        if np.sum((x - x[i]) ** 2 + (y - y[i]) ** 2 < (2 * dp) ** 2) >= 3:
            front = x[i]
            break
    gap = x.min() / dp
    near = x < 2 * dp
    height = y[near].max() / (2 * a.width) if near.any() else 0.0
    t = s.time * np.sqrt(2 * 9.81 / a.width)
    T.append(t); Z.append(front / a.width)
    worstGap = max(worstGap, gap)
    rows.append("%g,%.4f,%.4f,%.3f,%.4f" % (s.time, t, front / a.width, gap, height))
print("\n".join(rows))
print("\nsurge front against Martin & Moyce (1952), n^2 = 2:\nT,Z_experiment,Z_sph,difference")
diffs = []
for te, ze in MARTIN_MOYCE:
    if te <= max(T):
        zs = float(np.interp(te, T, Z))
        diffs.append(zs - ze)
        print("%.3f,%.3f,%.3f,%+.3f" % (te, ze, zs, zs - ze))
print("mean difference %+.3f, rms %.3f (Z = x/A); largest back-wall gap %.2f dp" %
      (np.mean(diffs), np.sqrt(np.mean(np.square(diffs))), worstGap))
if a.csv:
    open(a.csv, "w").write("\n".join(rows) + "\n")
