#!/usr/bin/env python3
# column.py CASE --width A : a collapsing 2D water column (height 2A at the back wall x = 0) per written time: the
# surge front Z = x_front / A against T = t sqrt(2 g / A), the back-wall gap (the nearest fluid particle's distance
# from x = 0, in dp) and the water height at the back wall (the highest fluid particle within 2 dp of it, / 2A).
# The front is compared with Martin & Moyce (1952, Phil. Trans. R. Soc. A 244, 312-324), their n^2 = 2 columns of
# a = 1.125 in and 2.25 in (Fig. 3 as digitised by Koshizuka & Oka 1996 and tabulated in PySPH's
# pysph/examples/db_exp_data.py, T = t sqrt(2 g / a)), until the front reaches the far wall. TrixiParticles.jl's
# exp_surge_front.csv (used here before 2026-12-17) puts the same front about sqrt(2) earlier in T: its time axis
# is t sqrt(g / a), so it is not used.
import argparse, os, re, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "python"))
import sphState

MARTIN_MOYCE = {"a = 1.125 in": [(0.849, 1.245), (1.212, 1.443), (1.602, 1.884), (2.283, 2.689), (2.950, 3.728),
                                 (3.598, 4.528), (3.905, 4.999), (4.592, 5.841), (4.961, 6.271), (5.316, 6.717)],
                "a = 2.25 in": [(0.832, 1.217), (1.219, 1.474), (1.997, 2.292), (2.547, 2.995), (3.345, 4.134),
                                (4.034, 4.944), (4.418, 5.881), (5.091, 6.980), (5.685, 7.945)]}

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--width", type=float, required=True)
ap.add_argument("--length", type=float, default=1.0, help="the tank's length: the far wall")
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
print("\nsurge front against Martin & Moyce (1952), n^2 = 2, until it reaches the far wall:\n"
      "column,T,Z_experiment,Z_sph,difference")
diffs = []
reached = next((t for t, z in zip(T, Z) if z * a.width > a.length - dp), max(T))
for column, points in MARTIN_MOYCE.items():
    for te, ze in points:
        if te <= reached and ze * a.width < a.length - dp:
            zs = float(np.interp(te, T, Z))
            diffs.append(zs - ze)
            print("%s,%.3f,%.3f,%.3f,%+.3f" % (column, te, ze, zs, zs - ze))
print("mean difference %+.3f, rms %.3f (Z = x/A, %d points); largest back-wall gap %.2f dp" %
      (np.mean(diffs), np.sqrt(np.mean(np.square(diffs))), len(diffs), worstGap))
if a.csv:
    open(a.csv, "w").write("\n".join(rows) + "\n")
