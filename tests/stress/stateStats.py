#!/usr/bin/env python3
# stateStats.py CASE : per written time, the quantities the stress suite tracks, from the particle files
# (particles.bin; read without VTK): fluid count, mean density / rho0 - 1, max |rho/rho0 - 1|, kinetic and
# potential energy per unit mass, max speed, the highest and lowest fluid particle, and the number of
# fluid particles outside the walls' box (read from system/sphMakeCaseDict is not needed: pass -box).
import argparse, os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "python"))
import sphState

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--rho0", type=float, default=1000.0)
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--box", type=float, nargs="+", help="xmin ymin [zmin] xmax ymax [zmax] of the tank")
a = ap.parse_args()

# Every file read before the table is printed: a bad one leaves no table to judge a run by.
states = [sphState.read(os.path.join(d, sphState.fileName)) for _, d in sphState.timeDirectories(a.case)]
print("time,step,fluid,mean_density_error,max_density_error,kinetic,potential,max_speed,lowest,highest,outside_walls")
for s in states:
    pos, vel, rho = s.position, s.velocity, s.density
    up = pos[:, s.dimension - 1]
    outside = 0
    if a.box:
        lo, hi = np.array(a.box[:s.dimension]), np.array(a.box[s.dimension:])
        outside = int(np.sum(np.any((pos < lo) | (pos > hi), axis=1)))
    e = rho / a.rho0 - 1
    print("%g,%d,%d,%.4e,%.4e,%.6e,%.6e,%.4f,%.5f,%.5f,%d" % (s.time, s.step, len(rho), e.mean(), np.abs(e).max(),
          0.5 * np.mean(np.sum(vel ** 2, axis=1)), a.g * up.mean(), np.sqrt(np.sum(vel ** 2, axis=1)).max(),
          up.min(), up.max(), outside))
