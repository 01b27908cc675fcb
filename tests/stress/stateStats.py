#!/usr/bin/env python3
# stateStats.py CASE : per written time, the quantities the stress suite tracks, from the particle files
# (particles.bin; read without VTK): fluid count, mean density / rho0 - 1, max |rho/rho0 - 1|, kinetic and
# potential energy per unit mass, max speed, the highest and lowest fluid particle, and the number of
# fluid particles outside the walls' box (read from system/sphMakeCaseDict is not needed: pass -box).
import argparse, glob, os, struct
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--rho0", type=float, default=1000.0)
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--box", type=float, nargs="+", help="xmin ymin [zmin] xmax ymax [zmax] of the tank")
a = ap.parse_args()

def read(path):
    raw = open(path, "rb").read()
    magic, version, dim, prec, bodies, nf, ns, t, dt, step, payload, checksum = struct.unpack("<8s4I2Q2dq2Q", raw[:80])
    assert magic == b"SPHSTATE" and version == 2, path  # version 2: positions in double
    real = np.float32 if prec == 4 else np.float64
    off = 80
    def take(n, dtype=real):
        nonlocal off
        v = np.frombuffer(raw, dtype=dtype, count=n, offset=off)
        off += v.nbytes
        return v.astype(np.float64)
    pos = np.stack([take(nf, np.float64) for _ in range(dim)], axis=1)
    vel = np.stack([take(nf) for _ in range(dim)], axis=1)
    rho = take(nf)
    return t, step, dim, pos, vel, rho

rows = []
for d in glob.glob(os.path.join(a.case, "*")):
    f = os.path.join(d, "particles.bin")
    try:
        float(os.path.basename(d))
    except ValueError:
        continue
    if os.path.exists(f):
        rows.append(read(f))
rows.sort(key=lambda r: r[0])
print("time,step,fluid,mean_density_error,max_density_error,kinetic,potential,max_speed,lowest,highest,outside_walls")
for t, step, dim, pos, vel, rho in rows:
    up = pos[:, dim - 1]
    outside = 0
    if a.box:
        lo, hi = np.array(a.box[:dim]), np.array(a.box[dim:])
        outside = int(np.sum(np.any((pos < lo) | (pos > hi), axis=1)))
    e = rho / a.rho0 - 1
    print("%g,%d,%d,%.4e,%.4e,%.6e,%.6e,%.4f,%.5f,%.5f,%d" % (t, step, len(rho), e.mean(), np.abs(e).max(),
          0.5 * np.mean(np.sum(vel ** 2, axis=1)), a.g * up.mean(), np.sqrt(np.sum(vel ** 2, axis=1)).max(),
          up.min(), up.max(), outside))
