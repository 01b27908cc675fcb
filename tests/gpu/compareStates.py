#!/usr/bin/env python3
# compareStates.py A/particles.bin B/particles.bin : per-field differences of two particle files
# (matched by particle id), e.g. a float run against a double run of the same case.
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "python"))
import sphState

def byId(path):
    """The file's state with its fluid particles in id order, so that two runs' particles line up."""
    s = sphState.read(path)
    order = np.argsort(s.fluidId)
    s.position, s.velocity, s.density, s.fluidId = s.position[order], s.velocity[order], s.density[order], s.fluidId[order]
    return s

a, b = byId(sys.argv[1]), byId(sys.argv[2])
d = np.linalg.norm(a.position - b.position, axis=1)
dv = np.linalg.norm(a.velocity - b.velocity, axis=1)
print("time %g vs %g  precision %d vs %d bytes" % (a.time, b.time, a.precision, b.precision))
print("position difference: rms %.3e m  max %.3e m   velocity difference: rms %.3e  max %.3e m/s   density rms %.3e kg/m3"
      % (np.sqrt((d ** 2).mean()), d.max(), np.sqrt((dv ** 2).mean()), dv.max(), np.sqrt(((a.density - b.density) ** 2).mean())))
height = lambda s: s.position[:, s.dimension - 1]
print("highest fluid particle: %.4f vs %.4f m;  mean height %.5f vs %.5f m" % (height(a).max(), height(b).max(), height(a).mean(), height(b).mean()))
