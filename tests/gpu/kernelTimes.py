#!/usr/bin/env python3
# kernelTimes.py NCU_CSV STEPS : where a step's time goes, per kernel, from
#   ncu --csv --metrics gpu__time_duration.sum --kernel-name-base demangled ... sphBenchmark -steps STEPS
# Kernels are named by the functor they run (solver/StepFunctors.H) or by their cub/CUDA name; the table
# gives the summed device time per step and its share, largest first.
import csv, re, sys

known = ["Extrapolation", "PairOnceRates", "FinishPairRates", "EvaluateRates", "GatherSorted", "AssignCell", "SignalAndAcceleration", "GuardCheck", "PredictHalfStep",
         "CorrectFullStep", "CorrectSymplectic", "Onesweep", "Histogram", "ExclusiveSum", "cellStart", "Scan", "Radix"]

def label(name):
    for k in known:
        if k in name:
            return k
    return re.sub(r"[<(].*", "", name)[:40]

path, steps = sys.argv[1], int(sys.argv[2])
lines = open(path).read().splitlines()
start = next(i for i, l in enumerate(lines) if l.startswith('"ID"'))
total, count = {}, {}
for row in csv.DictReader(lines[start:]):
    if row.get("Metric Name") != "gpu__time_duration.sum":
        continue
    scale = {"ns": 1e-6, "us": 1e-3, "usecond": 1e-3, "ms": 1.0, "msecond": 1.0, "nsecond": 1e-6}.get(row["Metric Unit"], 1e-6)
    k = label(row["Kernel Name"])
    total[k] = total.get(k, 0.0) + float(row["Metric Value"].replace(",", "")) * scale
    count[k] = count.get(k, 0) + 1
whole = sum(total.values())
print(f"{'kernel':<28} {'launches/step':>13} {'ms/step':>9} {'share':>7}")
for k, v in sorted(total.items(), key=lambda kv: -kv[1]):
    print(f"{k:<28} {count[k] / steps:>13.1f} {v / steps:>9.4f} {100 * v / whole:>6.1f}%")
print(f"{'sum of kernel times':<28} {sum(count.values()) / steps:>13.1f} {whole / steps:>9.4f}")
