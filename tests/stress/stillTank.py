#!/usr/bin/env python3
# stillTank.py CASE --tank XMIN YMIN [ZMIN] XMAX YMAX [ZMAX] : how still a tank at rest stays, per written time
# (issue 18's table): the pressure error |p - chi - rho0 g (H - z)| / (rho0 g H) (mean and max over the fluid,
# H the made water's top), the speed (mean and max), the free surface's drift (highest particle against the
# made one's, in dp), the gaps between each wall face and the nearest fluid particle (in dp; the made
# lattice has 0.5), and the first row's mean distance from each face (the particles within dp/2 of the
# nearest one: where the row sits, which the nearest particle of a noisy row understates). p is the particle's
# Tait pressure from its density (constant/fluidProperties).
import argparse, math, os, re, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "python"))
import sphState


def number(path, key):
    m = re.search(r"^\s*%s\s+([-+0-9.eE]+)\s*;" % key, open(path).read(), re.M)
    if not m:
        sys.exit("%s: no %s" % (path, key))
    return float(m.group(1))


ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--tank", type=float, nargs="+", required=True, help="the wall box: lo... hi...")
ap.add_argument("--csv", help="also write the table here")
a = ap.parse_args()
props = os.path.join(a.case, "constant", "fluidProperties")
rho0, gamma, c0 = number(props, "rho0"), number(props, "gamma"), number(props, "speedOfSound")
chi = number(props, "backgroundPressure")
g = 9.81
dp = number(os.path.join(a.case, "constant", "particleProperties"), "dp")
B = c0 * c0 * rho0 / gamma

states = [sphState.read(os.path.join(d, sphState.fileName)) for _, d in sphState.timeDirectories(a.case)]
dim = states[0].dimension
lo, hi = np.array(a.tank[:dim]), np.array(a.tank[dim:])
top0 = states[0].position[:, dim - 1].max()
H = top0 + 0.5 * dp - lo[dim - 1]
faces = ["floor"] + ["%s%s" % (axis, side) for axis in "xy"[:dim - 1] for side in ("Min", "Max")]
header = ("time,p_err_mean,p_err_max,speed_mean,speed_max,surface_drift_dp," + ",".join("gap_%s_dp" % f for f in faces) +
          "," + ",".join("row_%s_dp" % f for f in faces))


def distances(s):
    # Each fluid particle's distance from each face, in dp, in the faces' order.
    z = s.position[:, dim - 1]
    d = [(z - lo[dim - 1]) / dp]
    for axis in range(dim - 1):
        d += [(s.position[:, axis] - lo[axis]) / dp, (hi[axis] - s.position[:, axis]) / dp]
    return d


rows = [header]
for s in states:
    z = s.position[:, dim - 1]
    p = B * ((s.density / rho0) ** gamma - 1) + chi
    err = np.abs(p - chi - rho0 * g * (lo[dim - 1] + H - z)) / (rho0 * g * H)
    speed = np.sqrt(np.sum(s.velocity ** 2, axis=1))
    d = distances(s)
    gaps = [x.min() for x in d]
    firstRow = [x[x < x.min() + 0.5].mean() for x in d]
    rows.append("%g,%.5f,%.5f,%.5f,%.5f,%.3f," % (s.time, err.mean(), err.max(), speed.mean(), speed.max(),
                                                 (z.max() - top0) / dp) + ",".join("%.3f" % x for x in gaps + firstRow))
print("\n".join(rows))
if a.csv:
    open(a.csv, "w").write("\n".join(rows) + "\n")
