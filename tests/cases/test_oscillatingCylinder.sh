#!/usr/bin/env bash
# The oscillating-cylinder validation case (overset O-grid moved by
# swimmerMotion's heavePitch with no pitch, stock overPimpleDyMFoam) for a few
# fixed time steps: the O-grid's points equal the closed-form in-line motion
# x = -A sin(omega t) and the background stays; the moved mesh passes
# checkMesh; the impulse of the first step (the impulsive start from rest to
# -U_max) equals the potential-flow added mass times U_max; 2 ranks give the
# same points and forces that match to the overset stencil's decomposition
# difference.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/validation/oscillatingCylinder"

freshCase "$tutorial" oscillatingCylinder
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
setControl "adjustTimeStep no" "deltaT 0.001" "endTime 0.01" "writeControl timeStep" \
           "writeInterval 5" "writePrecision 17"
rm -rf "$WORK/oscillatingCylinderParallel"
cp -r . "$WORK/oscillatingCylinderParallel"
run overPimpleDyMFoam

"$SWIMFOAM_PYTHON" - <<'PY' || fail "points or forces differ from the closed form"
import math
import numpy as np, foamio
A, f = 0.7957747155, 0.2
w = 2*math.pi*f
X = foamio.read_vector_list("constant/polyMesh/points")
zone = None
for t in (0.005, 0.01):
    x = foamio.read_vector_list(f"{t:g}/polyMesh/points")
    moved = np.abs(x - X).max(axis=1) > 0
    err = np.abs(x[moved] - (X[moved] + [-A*math.sin(w*t), 0, 0])).max()
    bg = np.abs(x[~moved] - X[~moved]).max()
    r = np.hypot(X[moved, 0], X[moved, 1])
    print(f"t={t}: {moved.sum()} moved points (radius {r.min():.3f} to {r.max():.3f}), "
          f"max |x - closed form| = {err:.2e}, background max |dx| = {bg:.1e}")
    # the O-grid (r in [0.5, 1.5]) translates rigidly, nothing else moves
    assert err < 1e-12 and bg == 0
    assert abs(r.min() - 0.5) < 1e-6 and abs(r.max() - 1.5) < 1e-6
    assert zone is None or moved.sum() == zone
    zone = moved.sum()

F = foamio.read_force_dat("postProcessing/forces/0/force.dat")
assert F.shape[0] == 10 and np.isfinite(F).all(), F.shape
# Impulsive start: in the first (implicit Euler) step the fluid at rest
# takes up the potential flow of a cylinder moving at -U_max, so the
# pressure impulse on the cylinder is the added mass times U_max,
# rho pi D^2/4 U_max per metre of span (the viscous part and the cylinder's
# deceleration over the step add below 1 % at this step; 4 % at a step
# five times longer)
dt, Umax = 0.001, A*w
impulse = F[0, 4]*dt
expected = math.pi/4*Umax
print(f"first-step pressure impulse {impulse:.4f} N s/m, added mass x U_max "
      f"{expected:.4f}: {100*(impulse/expected - 1):+.2f} %")
assert abs(impulse/expected - 1) < 0.03
# no lateral force by symmetry (round-off of the solvers' tolerances)
assert np.abs(F[:, 2]).max() < 1e-3*np.abs(F[:, 1]).max()
PY
pass "O-grid follows x = -A sin(omega t) rigidly, background fixed, added-mass impulse"

run checkMesh -latestTime
grep -q "Mesh OK" log.checkMesh || fail "checkMesh on the moved mesh"
pass "moved mesh passes checkMesh"

cp 0.01/polyMesh/points "$WORK/oscillatingCylinder.points"
cp postProcessing/forces/0/force.dat "$WORK/oscillatingCylinder.force.dat"

cd "$WORK/oscillatingCylinderParallel"
runDecomposed overPimpleDyMFoam
run reconstructPar -latestTime
"$SWIMFOAM_PYTHON" - <<PY || fail "decomposed run differs from serial"
import numpy as np, foamio
a = foamio.read_vector_list("0.01/polyMesh/points")
b = foamio.read_vector_list("$WORK/oscillatingCylinder.points")
dp = np.abs(a - b).max()
fs = foamio.read_force_dat("$WORK/oscillatingCylinder.force.dat")
fp = foamio.read_force_dat("postProcessing/forces/0/force.dat")
assert fs.shape == fp.shape, (fs.shape, fp.shape)
d = abs(fs[-1, 1] - fp[-1, 1])/abs(fs[-1, 1])
print(f"serial vs 2 ranks: max |dx| = {dp:.1e}, last-step Fx relative difference = {d:.2e}")
assert dp < 1e-12 and d < 2e-3
PY
pass "2 ranks: same points, matching forces"
