#!/usr/bin/env bash
# The worked example tutorials/stock/heavingCylinder: v1912's own overset
# cylinder from the source package, made to heave by swimmerMotion. A frame
# that heaves along the 2D mesh's empty direction is refused with the entry
# to change; with the fixed frame the block's points follow the closed-form
# heave -h0 sin(2 pi f t) along z to the written precision (6 digits) over
# 100 steps to t = 0.5 (where it is -0.2), the background stays.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/stock/heavingCylinder"

freshCase "$tutorial" heavingCylinder
if ./Allrun -endTime 0.05 -vertical "(0 0 1)" > log.Allrun 2>&1; then
    fail "a heave along the empty direction y was not refused"
fi
log=cylinder/cylinderAndBackground/log.overPimpleDyMFoam
grep -q "move the body along the empty direction (0 1 0)" "$log" \
    && grep -q "change keyword 'vertical' to the empty direction, vertical (0 1 0)" "$log" \
    || { tail -20 log.Allrun "$log" >&2; fail "no refusal naming the empty direction and 'vertical'"; }
pass "heave along the empty direction refused, naming 'vertical' and (0 1 0)"

./Allclean
./Allrun -endTime 0.5 > log.Allrun 2>&1 || { tail -20 log.Allrun >&2; fail "Allrun"; }
cd cylinder/cylinderAndBackground
grep -q "moving 1650 points of 750 cells with heavePitch" log.overPimpleDyMFoam \
    || fail "swimmerMotion does not move the O-grid's 750 cells"
"$SWIMFOAM_PYTHON" - <<'PY' || fail "block displacement differs from the closed form"
import glob, math, numpy as np, foamio
X = foamio.read_vector_list("constant/polyMesh/points")
O = foamio.read_vector_list("../cylinderMesh/constant/polyMesh/points")
# The O-grid's points in the merged mesh: the cellZone's points (mergeMeshes
# copies them; no background point coincides with one)
key = {tuple(p) for p in O}
inZone = np.array([tuple(p) in key for p in X])
assert inZone.sum() == len(O), (inZone.sum(), len(O))

def bound(x):
    # half a unit in the 6th significant digit of the written coordinate
    return 0.5*10.0**(np.floor(np.log10(np.maximum(np.abs(x), 1e-30))) - 5)

times = sorted(float(t) for t in (d.split("/")[0] for d in glob.glob("[0-9]*/polyMesh/points")))
assert times and abs(times[-1] - 0.5) < 1e-12, times
worst = 0
for t in times:
    x = foamio.read_vector_list(f"{t:g}/polyMesh/points")
    # heavePitch heave h0 sin(2 pi f t) along eta = vertical ^ longitudinal
    # = (0 1 0) ^ (1 0 0) = (0 0 -1); h0 = 0.2, f = 0.5 Hz
    dz = -0.2*math.sin(2*math.pi*0.5*t)
    ez = np.where(inZone, X[:, 2] + dz, X[:, 2])
    err = np.abs(x[:, 2] - ez)/bound(x[:, 2])
    assert (x[:, :2] == X[:, :2]).all(), f"t = {t}: x or y moved"
    assert (x[~inZone] == X[~inZone]).all(), f"t = {t}: background points moved"
    worst = max(worst, err.max())
    print(f"t = {t:g}: block dz = {dz:+.6f} (closed form), largest |z - closed form|"
          f" = {err.max():.2f} x half the 6th digit, {inZone.sum()} block points")
assert worst <= 1 + 1e-9, worst
PY
pass "block heaves by -0.2 sin(pi t) along z to the written precision, background still"
