#!/usr/bin/env python3
# errorWindows.py ERROR_CSV : the mean of sphError's error_percent over [0.5, 2.15] s and [1.5, 2.15] s (issue 18's
# Scott Russell targets), from postProcessing/sphError/error.csv (time,error_percent,...).
import csv, sys
rows = [(float(r["time"]), float(r["error_percent"])) for r in csv.DictReader(open(sys.argv[1]))]
for lo, hi in ((0.5, 2.15), (1.5, 2.15)):
    window = [e for t, e in rows if lo - 1e-9 <= t <= hi + 1e-9]
    print("Eq. 15 mean over [%g, %g] s: %.2f %% (%d times)" % (lo, hi, sum(window) / len(window), len(window)))
