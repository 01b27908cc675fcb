#!/usr/bin/env python3
# compareStates.py A/particles.bin B/particles.bin : per-field differences of two particle files
# (matched by particle id), e.g. a float run against a double run of the same case.
import struct, sys
import numpy as np

def read(path):
    raw = open(path, "rb").read()
    magic, version, dim, prec, bodies, nf, ns, t, dt, step, payload, checksum = struct.unpack("<8s4I2Q2dq2Q", raw[:80])
    assert magic == b"SPHSTATE" and version == 2, path  # version 2: positions in double
    real = np.float32 if prec == 4 else np.float64
    off = 80
    def take(dtype, n):
        nonlocal off
        a = np.frombuffer(raw, dtype=dtype, count=n, offset=off)
        off += a.nbytes
        return a.astype(np.float64) if dtype != np.int32 else a
    pos = np.stack([take(np.float64, nf) for _ in range(dim)], axis=1)
    vel = np.stack([take(real, nf) for _ in range(dim)], axis=1)
    rho = take(real, nf)
    ids = take(np.int32, nf)
    order = np.argsort(ids)
    return dict(time=t, pos=pos[order], vel=vel[order], rho=rho[order], dim=dim, prec=prec)

a, b = read(sys.argv[1]), read(sys.argv[2])
d = np.linalg.norm(a["pos"] - b["pos"], axis=1)
dv = np.linalg.norm(a["vel"] - b["vel"], axis=1)
print("time %g vs %g  precision %d vs %d bytes" % (a["time"], b["time"], a["prec"], b["prec"]))
print("position difference: rms %.3e m  max %.3e m   velocity difference: rms %.3e  max %.3e m/s   density rms %.3e kg/m3"
      % (np.sqrt((d ** 2).mean()), d.max(), np.sqrt((dv ** 2).mean()), dv.max(), np.sqrt(((a["rho"] - b["rho"]) ** 2).mean())))
top = lambda s: s["pos"][:, s["dim"] - 1].max()
print("highest fluid particle: %.4f vs %.4f m;  mean height %.5f vs %.5f m" % (top(a), top(b), a["pos"][:, a["dim"] - 1].mean(), b["pos"][:, b["dim"] - 1].mean()))
