"""Serial against decomposed run of a case test: the largest difference of
columns of two whitespace tables, relative to the serial column's largest
magnitude.

    compareRuns.py SERIAL PARALLEL NAME=COLUMN:TOL ...
"""
import sys

import numpy as np

serial = np.loadtxt(sys.argv[1], ndmin=2)
parallel = np.loadtxt(sys.argv[2], ndmin=2)
assert serial.shape == parallel.shape, (serial.shape, parallel.shape)
assert np.isfinite(parallel).all(), "non-finite values in " + sys.argv[2]
ok = True
report = []
for spec in sys.argv[3:]:
    name, rest = spec.split("=")
    column, tol = rest.split(":")
    s, p = serial[:, int(column)], parallel[:, int(column)]
    d = np.abs(p - s).max()/max(np.abs(s).max(), 1e-300)
    report.append(f"{name} {d:.2e} (< {tol})")
    ok = ok and d < float(tol)
print(f"serial vs {sys.argv[2]}: relative difference " + ", ".join(report))
sys.exit(0 if ok else 1)
