#!/usr/bin/env python3
# kleefsman.py CASE [--csv FILE] [--png FILE] : runBoundaries' kleefsman3D case (SPHERIC test 2, the MARIN dam break
# against a box) against the experiment's record (tests/validation/data/kleefsman2005_spheric2.csv): the box's
# pressures P1-P8 (the probes `boxPressure`, every step) and the water heights H1-H4 (the wave gauges `waterHeight`).
# Both records are first averaged over 5 ms: a probe's value every step carries the weakly compressible fluid's
# acoustic noise (kPa at a few hundred Hz), which the experiment's sensors, 1 kHz and a face of their own, do not.
# For each signal over the simulated part of the record: the arrival (pressure past 500 Pa, height past 0.02 m; the
# experiment's noise is about 100 Pa and 1 mm), the first impact's peak (P1-P4 in 0.3-0.8 s) or the record's (the
# others), the impulse (the integral over the record) and the rms of SPH - experiment on the experiment's times.
# Prints the table, writes it (--csv) and draws both records, unaveraged, of every signal (--png, gnuplot).
import argparse, os, shutil, subprocess
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
names = ["P%d" % i for i in range(1, 9)] + ["H%d" % i for i in range(1, 5)]

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--csv", help="the table, one row a signal")
ap.add_argument("--png", help="the records, experiment and SPH, one panel a signal (gnuplot)")
a = ap.parse_args()

experiment = np.loadtxt(os.path.join(here, "data", "kleefsman2005_spheric2.csv"), delimiter=",", comments="#",
                        skiprows=12)
te = experiment[:, 0]


def series(folder, file):
    """A function object's record: time, then its columns after the step; NaN (no fluid there) reads 0."""
    d = np.loadtxt(os.path.join(a.case, "postProcessing", folder, "0", file), comments="#")
    return d[:, 0], np.nan_to_num(d[:, 2:], nan=0.0)


tp, pressures = series("boxPressure", "p.dat")
th, heights = series("waterHeight", "waterHeight.dat")
end = min(tp[-1], th[-1], te[-1])
inside = te <= end


def smooth(t, v, width=0.005):
    """v averaged over `width` seconds about each of the record's times (uneven steps: by the cumulative integral)."""
    c = np.concatenate([[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    lo, hi = np.clip(t - width / 2, t[0], t[-1]), np.clip(t + width / 2, t[0], t[-1])
    span = np.maximum(hi - lo, 1e-12)
    return (np.interp(hi, t, c) - np.interp(lo, t, c)) / span


integral = getattr(np, "trapezoid", None) or np.trapz   # NumPy 2 renamed trapz


def arrival(t, v, threshold):
    past = np.nonzero(v > threshold)[0]
    return t[past[0]] if len(past) else float("nan")


def peak(t, v, window):
    m = (t >= window[0]) & (t <= window[1])
    return float(np.max(v[m])) if m.any() else float("nan")


rows = []
for k, name in enumerate(names):
    pressure = name[0] == "P"
    ts, vs = (tp, pressures[:, k]) if pressure else (th, heights[:, k - 8])
    ve = experiment[:, 1 + k]
    se, ss = smooth(te, ve), smooth(ts, vs)
    threshold = 500.0 if pressure else 0.02
    window = (0.3, 0.8) if name in ("P1", "P2", "P3", "P4") else (0.0, end)
    sim = np.interp(te[inside], ts, ss)
    rows.append(dict(
        signal=name, unit="Pa" if pressure else "m",
        arrival_exp=arrival(te[inside], se[inside], threshold) if name != "H4" else float("nan"),
        arrival_sph=arrival(ts, ss, threshold) if name != "H4" else float("nan"),
        peak_exp=peak(te[inside], se[inside], window), peak_sph=peak(ts, ss, window),
        impulse_exp=float(integral(ve[inside], te[inside])), impulse_sph=float(integral(vs[ts <= end], ts[ts <= end])),
        rms=float(np.sqrt(np.mean((sim - se[inside]) ** 2)))))

print("Kleefsman et al. (2005), SPHERIC test 2, to t = %.2f s (experiment: tests/validation/data/"
      "kleefsman2005_spheric2.csv)" % end)
print("%-4s %-4s %9s %9s  %10s %10s  %11s %11s %7s  %9s" % ("", "unit", "arrives", "(exp)", "peak", "(exp)",
                                                            "impulse", "(exp)", "ratio", "rms"))
for r in rows:
    ratio = r["impulse_sph"] / r["impulse_exp"] if r["impulse_exp"] else float("nan")
    fmt = "%-4s %-4s %9.3f %9.3f  %10.0f %10.0f  %11.1f %11.1f %7.2f  %9.0f" if r["unit"] == "Pa" else \
          "%-4s %-4s %9.3f %9.3f  %10.3f %10.3f  %11.4f %11.4f %7.2f  %9.4f"
    print(fmt % (r["signal"], r["unit"], r["arrival_sph"], r["arrival_exp"], r["peak_sph"], r["peak_exp"],
                 r["impulse_sph"], r["impulse_exp"], ratio, r["rms"]))
print("both records averaged over 5 ms; arrives: first past 500 Pa / 0.02 m [s]; peak: P1-P4 the first impact"
      " (0.3-0.8 s), the others the record's; impulse: integral over the record [Pa s / m s]; rms: SPH - experiment")
if a.csv:
    with open(a.csv, "w") as f:
        keys = list(rows[0].keys())
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(r[k] if isinstance(r[k], str) else "%.6g" % r[k] for k in keys) + "\n")
if a.png:
    record = a.png + ".dat"   # both records on the experiment's times, one column pair a signal
    sims = [np.interp(te[inside], tp, pressures[:, k]) for k in range(8)] + \
           [np.interp(te[inside], th, heights[:, k]) for k in range(4)]
    np.savetxt(record, np.column_stack([te[inside]] + [c for k in range(12) for c in (experiment[inside, 1 + k], sims[k])]),
               fmt="%.5g")
    panels = "\n".join(
        "set title '%s'; set ylabel '%s'; plot '%s' using 1:%d with lines lc rgb 'black' title 'experiment', "
        "'' using 1:%d with lines lc rgb 'red' title 'SPH'" % (n, "p [Pa]" if n[0] == "P" else "h [m]", record,
                                                               2 + 2 * k, 3 + 2 * k) for k, n in enumerate(names))
    if shutil.which("gnuplot") is None:
        raise SystemExit("no gnuplot here: the records are in " + record)
    subprocess.run(["gnuplot"], check=True, text=True, input="""
set terminal pngcairo size 1600,1200
set output '%s'
set multiplot layout 3,4 title 'Kleefsman et al. (2005), SPHERIC test 2: %s'
set xlabel 't [s]'
set key top right
%s
unset multiplot
""" % (a.png, os.path.basename(os.path.abspath(a.case)), panels))
