#!/usr/bin/env bash
# The viscous stress on the swimmers' walls, evaluated once per state of the
# flow and shared by every swimmer and consumer (class viscousStress), on
# the in-line pair (schools/carangiformPair2D) for a few fixed steps of
# overSwimFoam with three coupling iterations a step:
#  (a) the forces, the body motion and every swimmingPerformance column of
#      both swimmers equal those of the same run with the stress evaluated
#      by each consumer on its own (OptimisationSwitches viscousStressCache
#      0) to 1e-13 of each column's largest value, and each swimmer's
#      forces equal OpenFOAM's forces function object's on its patch (an
#      independent integration of the stock stress);
#  (b) shared, the stress is evaluated once per mesh update (a new
#      velocity each) and at most once more per step (the final fields),
#      against once per swimmer and consumer without sharing, at least
#      twice as often (OpenFOAM's profiling, calls of
#      viscousStress::evaluate).
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/pairCase.sh"

steps=6
prepare inLine viscousStressShared
setControl "endTime $(python3 -c "print($steps*$dt)")" "writeInterval $steps" \
    "profiling { active true; cpuInfo false; memInfo false; sysInfo false; }"
setEntry system/fvSolution PIMPLE/nOuterCorrectors 3
for s in leader follower; do
    setEntry constant/dynamicMeshDict swimmerMotionCoeffs/swimmers/$s/body/coupling/tolerance 1e-12
    setEntry system/controlDict functions/swimPerf${s^}/writePrecision 17
done
setEntry constant/dynamicMeshDict swimmerMotionCoeffs/writePrecision 17
rm -rf "$WORK/viscousStressEach"
cp -r . "$WORK/viscousStressEach"
run overSwimFoam
cd "$WORK/viscousStressEach"
setEntry system/controlDict OptimisationSwitches "{ viscousStressCache 0; }"
run overSwimFoam

"$SWIMFOAM_PYTHON" - "$WORK/viscousStressShared" "$WORK/viscousStressEach" <<'PY' \
    || fail "(a) the shared stress changes the forces or the metrics"
import os, sys
import numpy as np
import swimfoam
shared, each = sys.argv[1], sys.argv[2]
worst = {}
for s in ("leader", "follower"):
    for what, path in (("body", f"postProcessing/swimmerMotion/{s}/0/body.dat"),
                       ("swimPerf", f"postProcessing/swimPerf{s[0].upper() + s[1:]}/0/swimmingPerformance.dat")):
        a, b = (swimfoam.read_table(os.path.join(c, path)) for c in (shared, each))
        assert a.names == b.names and a.rows() == b.rows() >= 6, (path, a.rows(), b.rows())
        for n in a.names:
            x, y = a[n], b[n]
            if not np.issubdtype(x.dtype, np.number):
                continue
            ok = np.isfinite(x)
            assert (ok == np.isfinite(y)).all(), (path, n)
            scale = np.abs(x[ok]).max() if ok.any() else 0.0
            d = np.abs(x[ok] - y[ok]).max()/scale if scale > 0 else 0.0
            worst[(s, what, n)] = d
    # the independent integration: OpenFOAM's forces on the swimmer's patch
    # (e = -x), rows at the same times
    body = swimfoam.body_history(shared, s)
    f = swimfoam.read_table(os.path.join(shared, f"postProcessing/forces_{s}/0/force.dat"))
    assert f.rows() == body.rows() and np.allclose(f["Time"], body["time"], rtol=0, atol=1e-12), s
    scale = np.abs(body["F"]).max()
    for n, m in (("Fpressure", "pressure_x"), ("Fviscous", "viscous_x"), ("F", "total_x")):
        worst[(s, "forces", n)] = np.abs(body[n] + f[m]).max()/scale
big = max(worst, key=worst.get)
print(f"{len(worst)} columns; largest relative difference {worst[big]:.1e} ({' '.join(big)})")
assert all(d <= 1e-13 for d in worst.values()), {k: d for k, d in worst.items() if d > 1e-13}
PY
pass "(a) shared stress: forces, motion and metrics as with the stress of each consumer (1e-13)"

"$SWIMFOAM_PYTHON" - "$WORK/viscousStressShared" "$WORK/viscousStressEach" "$steps" <<'PY' \
    || fail "(b) the stress is not evaluated once per flow state"
import os, sys
from swimfoam.profiling import read_profiling
steps = int(sys.argv[3])
def calls(case, name):
    last = max((d for d in os.listdir(case)
                if os.path.isfile(os.path.join(case, d, "uniform", "profiling"))), key=float)
    prof = read_profiling(os.path.join(case, last, "uniform", "profiling"))
    return sum(s.calls for p, s in prof.items()
               if p[-1] == name and name not in p[:-1])
shared, each = (calls(c, "viscousStress::evaluate") for c in sys.argv[1:3])
updates = calls(sys.argv[1], "overSwimFoam::mesh.update")
print(f"{steps} steps, {updates} mesh updates: the stress evaluated {shared} times shared, "
      f"{each} times by each consumer")
# each coupling iteration's mesh update sees a new velocity: one evaluation
# each, the final fields' shared with the next step's first update
assert updates <= shared <= updates + steps, (shared, updates)
assert each >= 2*shared, (shared, each)
PY
pass "(b) the stress evaluated once per mesh update, at most once more per step"
