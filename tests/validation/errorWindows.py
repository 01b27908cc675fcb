#!/usr/bin/env python3
# errorWindows.py ERROR_CSV : the mean of sphError's error_percent over [0.5, 2.15] s and [1.5, 2.15] s (issue 18's
# Scott Russell targets), from postProcessing/sphError/error.csv (time,error_percent,...), with the same windows'
# means of the sech^2 floor (the least error of any sech^2: what the wave's shape alone costs) and of the best
# sech^2's width over Eq. 13's for its height.
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for lo, hi in ((0.5, 2.15), (1.5, 2.15)):
    window = [r for r in rows if lo - 1e-9 <= float(r["time"]) <= hi + 1e-9]
    mean = lambda key: sum(float(r[key]) for r in window) / len(window)
    print("Eq. 15 mean over [%g, %g] s: %.2f %% (%d times); sech^2 floor %.2f %%, width / Eq. 13 %.3f"
          % (lo, hi, mean("error_percent"), len(window), mean("sech2_floor_percent"), mean("sech2_width_over_eq13")))
