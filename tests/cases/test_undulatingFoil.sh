#!/usr/bin/env bash
# The tethered tutorial (overset, stock overPimpleDyMFoam + swimmerMotion) for a
# few fixed time steps: the overset block's points equal the closed-form
# travellingWave displacement and the background stays; a restart reproduces
# the uninterrupted run's points exactly; 2 ranks give the same points and
# forces that match to the overset stencil's decomposition difference.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/tethered/undulatingFoil2D"

freshCase "$tutorial" undulatingFoil
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
setControl "adjustTimeStep no" "deltaT 0.002" "endTime 0.02" "writeControl timeStep" \
           "writeInterval 5" "writePrecision 17"
rm -rf "$WORK/undulatingFoilParallel"
cp -r . "$WORK/undulatingFoilParallel"
run overPimpleDyMFoam

"$SWIMFOAM_PYTHON" - <<'PY' || fail "points differ from the travellingWave closed form"
import numpy as np, foamio
X = foamio.read_vector_list("constant/polyMesh/points")
zone = None
for t in (0.01, 0.02):
    x = foamio.read_vector_list(f"{t:g}/polyMesh/points")
    moved = np.abs(x - X).max(axis=1) > 0
    xi = np.clip(X[:, 0], 0, 1)               # lateralShift clamps to the body
    f, L, lam = 2.0, 1.0, 0.95
    r = 0.5*(1 - np.cos(np.pi*t/0.5))         # cosine ramp, duration 0.5
    a = 0.02 - 0.08*xi + 0.16*xi**2
    h = L*a*np.sin(2*np.pi*L/lam*xi - 2*np.pi*f*t)*r
    err = np.abs(x[moved, 1] - (X[moved, 1] + h[moved])).max()
    errx = np.abs(x[:, [0, 2]] - X[:, [0, 2]]).max()
    # the moved points are the C-grid's: the background (x outside it) stays
    bg = np.abs(x[~moved] - X[~moved]).max()
    print(f"t={t}: {moved.sum()} moved points, max |y - closed form| = {err:.2e}, "
          f"max |dx, dz| = {errx:.1e}, background max |dx| = {bg:.1e}")
    assert err < 1e-12 and errx < 1e-15 and bg == 0
    assert zone is None or moved.sum() == zone   # same points every step
    zone = moved.sum()
PY
pass "overset block follows the closed-form body wave, background fixed"

cp 0.02/polyMesh/points "$WORK/undulatingFoil.points"
cp postProcessing/forces/0/force.dat "$WORK/undulatingFoil.force.dat"
rm -rf 0.02
LOGSUFFIX=.restart run overPimpleDyMFoam
cmp -s 0.02/polyMesh/points "$WORK/undulatingFoil.points" || fail "restart points differ"
pass "restart from 0.01 reproduces the points at 0.02 bit for bit"

cd "$WORK/undulatingFoilParallel"
runDecomposed overPimpleDyMFoam
run reconstructPar -latestTime
"$SWIMFOAM_PYTHON" - <<PY || fail "decomposed run differs from serial"
import numpy as np, foamio
a = foamio.read_vector_list("0.02/polyMesh/points")
b = foamio.read_vector_list("$WORK/undulatingFoil.points")
dp = np.abs(a - b).max()
fs = foamio.read_force_dat("$WORK/undulatingFoil.force.dat")
fp = foamio.read_force_dat("postProcessing/forces/0/force.dat")
assert fs.shape == fp.shape, (fs.shape, fp.shape)
# total force (Fx, Fy) of the last step; relative to its magnitude
d = np.abs(fs[-1, 1:3] - fp[-1, 1:3]).max()/np.abs(fs[-1, 1:3]).max()
print(f"serial vs 2 ranks: max |dx| = {dp:.1e}, last-step force relative difference = {d:.2e}")
# v1912's overset stencil picks donors per processor, so decomposed forces
# differ at the 1e-4 level (measured 3e-4 to 6e-4, also with converged
# linear solvers); the points are identical
assert dp < 1e-12 and d < 2e-3
PY
pass "2 ranks: same points, matching forces"
