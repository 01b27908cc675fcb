#!/usr/bin/env python3
# lobovsky.py CASE [--csv FILE] : the far wall's pressure at z = 15 mm of runBoundaries' lobovsky2D case (the probe
# `sensor2`, every step) against Lobovsky et al. (2014, J. Fluids Struct. 48, 407-434), H = 300 mm, sensor 2, Fig. 31:
# the 2.5th percentile, median and 97.5th percentile of their repeated experiments (tests/validation/data). Both in
# t/T, T = sqrt(H/g), and p/(rho0 g H). Prints the first impact's peak and time against the median's, the mean
# pressure over the plateau after it (t/T 3.5-5.5) and the share of the record inside the experiments' 95 % band,
# and writes the simulated record resampled on the experiment's times (--csv) and its plot (--png, gnuplot).
import argparse, os, subprocess
import numpy as np

H, g, rho0 = 0.3, 9.81, 1000.0
T = (H / g) ** 0.5
here = os.path.dirname(os.path.abspath(__file__))

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("--csv")
ap.add_argument("--png", help="with --csv: the record against the band, drawn by gnuplot")
a = ap.parse_args()

# Columns t_over_T, p2.5, median, p97.5 under a commented header.
experiment = np.loadtxt(os.path.join(here, "data", "lobovsky2014_H300_sensor2.csv"), delimiter=",", comments="#",
                        skiprows=5)
te, low, median, high = experiment.T
record = np.loadtxt(os.path.join(a.case, "postProcessing", "sensor2", "0", "p.dat"), comments="#")
ts, ps = record[:, 0] / T, np.nan_to_num(record[:, 2] / (rho0 * g * H), nan=0.0)
inside = te <= ts[-1]
sim = np.interp(te[inside], ts, ps)


def impact(t, p, window=(1.5, 3.5)):
    m = (t >= window[0]) & (t <= window[1])
    i = np.argmax(p[m])
    return t[m][i], p[m][i]


def plateau(t, p, window=(3.5, 5.5)):
    m = (t >= window[0]) & (t <= window[1])
    return float(np.mean(p[m]))


tImpactE, pImpactE = impact(te, median)
tImpactS, pImpactS = impact(ts, ps)
# The first impact's peak in a 0.05 T window (the experiments' sensor averages over its 4.5 mm face and its
# sampling; one step of the probe is a point value).
smooth = np.convolve(sim, np.ones(3) / 3, mode="same")
tSmooth, pSmooth = impact(te[inside], smooth)
band = float(np.mean((sim >= low[inside]) & (sim <= high[inside])))
print("Lobovsky et al. (2014) H = 300 mm, sensor 2 (z = 15 mm), p/(rho g H) against t/T:")
print("first impact: experiment median %.3f at t/T %.3f; SPH %.3f at %.3f (point value), %.3f at %.3f on the"
      " experiment's times averaged over 0.017 T" % (pImpactE, tImpactE, pImpactS, tImpactS, pSmooth, tSmooth))
print("plateau t/T 3.5-5.5: experiment median %.3f, SPH %.3f" % (plateau(te, median), plateau(te[inside], sim)))
print("share of the record (t/T 0-%.2f) inside the experiments' 2.5-97.5 %% band: %.1f %%" % (te[inside][-1], 100 * band))
if a.csv:
    with open(a.csv, "w") as f:
        f.write("t_over_T,sph,p2.5,median,p97.5\n")
        for row in zip(te[inside], sim, low[inside], median[inside], high[inside]):
            f.write("%.5g,%.5g,%.5g,%.5g,%.5g\n" % row)
if a.csv and a.png:
    subprocess.run(["gnuplot"], check=True, text=True, input="""
set terminal pngcairo size 900,500
set output '%s'
set datafile separator ','
set xlabel 't / T,  T = sqrt(H/g)'
set ylabel 'p / (rho g H)'
set title 'Lobovsky et al. (2014), H = 300 mm, sensor 2 (z = 15 mm): %s'
set key top left
set xrange [1.5:7.2]
plot '%s' using 1:3:5 with filledcurves lc rgb '#cccccc' title 'experiments, 2.5-97.5 %%', \
     '' using 1:4 with lines lc rgb 'black' dt 2 title 'experiments, median', \
     '' using 1:2 with lines lc rgb 'red' title 'SPH'
""" % (a.png, os.path.basename(os.path.abspath(a.case)), a.csv))
