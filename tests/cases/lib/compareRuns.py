"""Serial against decomposed run of a case test: the largest difference of
named columns of two swimFoam tables (read by their headers with the
swimfoam package), relative to the serial column's largest magnitude.

    compareRuns.py SERIAL PARALLEL COLUMN:TOL ...
"""
import sys

import numpy as np
import swimfoam

serial = swimfoam.read_table(sys.argv[1])
parallel = swimfoam.read_table(sys.argv[2])
assert serial.array().shape == parallel.array().shape, \
    (serial.array().shape, parallel.array().shape)
assert np.isfinite(parallel.array()).all(), "non-finite values in " + sys.argv[2]
ok = True
report = []
for spec in sys.argv[3:]:
    name, tol = spec.rsplit(":", 1)
    s, p = serial[name], parallel[name]
    d = np.abs(p - s).max()/max(np.abs(s).max(), 1e-300)
    report.append(f"{name} {d:.2e} (< {tol})")
    ok = ok and d < float(tol)
print(f"serial vs {sys.argv[2]}: relative difference " + ", ".join(report))
sys.exit(0 if ok else 1)
