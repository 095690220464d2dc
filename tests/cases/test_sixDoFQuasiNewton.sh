#!/usr/bin/env bash
# The carangiform2D swimmer free in surge, sway and yaw (sixDoF, plane and
# axis constraints; sway added mass ~10 times its mass) under overSwimFoam's
# strong coupling, 12 outer correctors, for 12 steps:
#  (a) with the default coupling (quasiNewton, interfaceQuasiNewton) every
#      step converges to the tolerance within maxIterations, and the body
#      satisfies its equation of motion along the swimming direction with
#      the step's final fluid force;
#  (b) with 'method relaxation' and the relaxation the sway needs (0.1) most
#      of the same steps do not converge (the surge contracts by ~0.9 per
#      iteration): (a) fails on that coupling;
#  (c) 2 ranks follow the serial quasiNewton run (4 steps).
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/selfPropelled/carangiform2D"
steps=12
dt=0.005
start=$SECONDS

freshCase "$tutorial" sixDoFQuasiNewton
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
setControl "adjustTimeStep no" "deltaT $dt" "endTime $(python3 -c "print($steps*$dt)")" \
           "writeControl timeStep" "writeInterval $steps" "writePrecision 17"
setEntry system/fvSolution PIMPLE/nOuterCorrectors 12
setEntry system/fvSolution PIMPLE/moveMeshOuterCorrectors true
convergedSolvers 1e-13
# The neutrally buoyant NACA 0012 body (mass as the tutorial's surge body),
# centre of mass at 0.42 L, yaw inertia ~ m L^2/12
setEntry constant/dynamicMeshDict swimmerMotionCoeffs/body "{
        type            sixDoF;
        mass            0.0081706;
        centreOfMass    (0.42 0 0);
        momentOfInertia (1e-4 7e-4 7e-4);
        solver          { type Newmark; }
        constraints
        {
            inPlane { sixDoFRigidBodyMotionConstraint plane; normal (0 0 1); }
            yaw     { sixDoFRigidBodyMotionConstraint axis;  axis (0 0 1); }
        }
        coupling        { tolerance 1e-5; maxIterations 11; initialRelaxation 0.1; }
    }"
for c in Relaxation Parallel; do
    rm -rf "$WORK/sixDoFQuasiNewton$c"
    cp -r . "$WORK/sixDoFQuasiNewton$c"
done
(cd "$WORK/sixDoFQuasiNewtonRelaxation" &&
    setEntry constant/dynamicMeshDict swimmerMotionCoeffs/body/accelerationRelaxation 0.1 &&
    setEntry constant/dynamicMeshDict swimmerMotionCoeffs/body/coupling "{
        tolerance 1e-5; maxIterations 11; method relaxation; }")

# Serial quasiNewton and relaxation at once, one core each
run overSwimFoam & qn=$!
(cd "$WORK/sixDoFQuasiNewtonRelaxation" && run overSwimFoam) & relaxed=$!
wait $qn || fail "overSwimFoam, quasiNewton"
wait $relaxed || fail "overSwimFoam, relaxation"

# coupling CASE CONVERGED : body.dat's coupling columns (and the equation of
# motion) of CASE; CONVERGED 1: all steps converged, 0: none did
coupling() {
    "$SWIMFOAM_PYTHON" - "$@" <<'PY'
import sys
import numpy as np
import swimfoam
case, expectConverged = sys.argv[1], sys.argv[2] == "1"
body = swimfoam.read_table(f"{case}/postProcessing/swimmerMotion/0/body.dat")
d = f"{case}/constant/dynamicMeshDict"
m = swimfoam.scalar(d, "swimmerMotionCoeffs/body/mass")
tol = swimfoam.scalar(d, "swimmerMotionCoeffs/body/coupling/tolerance")
maxIt = int(swimfoam.scalar(d, "swimmerMotionCoeffs/body/coupling/maxIterations"))
t, a, F, it, res = (body[n] for n in (
    "time", "acceleration", "F", "couplingIterations", "couplingResidual"))
log = open(f"{case}/log.overSwimFoam").read()
print(f"{case}: {len(t)} steps")
print("  coupling iterations per step:", " ".join(f"{n:.0f}" for n in it))
print("  coupling residual per step:", " ".join(f"{r:.1e}" for r in res))
assert len(t) == 12 and np.isfinite(np.c_[a, F, res]).all()
if expectConverged:
    assert (it >= 1).all() and (it <= maxIt).all() and (res <= tol).all()
    assert log.count("overSwimFoam: body coupling converged after") == len(t)
    assert "NOT converged" not in log
    # m a = F along the swimming direction: the body takes the converged
    # load, within the tolerance (m tol as a force) of the one it was
    # solved with; F is the step's final fields' force, after the outer
    # correctors that followed convergence
    eom = abs(m*a - F)
    print(f"  max |m a - F| = {eom.max():.2e} N (m tol {m*tol:.2e} N,"
          f" max |F| {abs(F).max():.2e} N)")
    assert eom.max() <= m*tol
else:
    # Most steps end at maxIterations, above the tolerance
    stuck = (res > tol) & (it == maxIt)
    print(f"  {stuck.sum()} of {len(t)} steps not converged")
    assert stuck.sum() > len(t)//2
    assert log.count("NOT converged") == stuck.sum()
PY
}
coupling . 1 || fail "quasiNewton coupling"
pass "quasiNewton: every step converged within maxIterations, m a = F"
coupling "$WORK/sixDoFQuasiNewtonRelaxation" 0 || fail "relaxation coupling"
pass "relaxation (the old coupling): not converged"

cd "$WORK/sixDoFQuasiNewtonParallel"
setControl "endTime $(python3 -c "print(4*$dt)")" "writeInterval 4"
simpleDecomposition 2 "(2 1 1)"
runDecomposed overSwimFoam
"$SWIMFOAM_PYTHON" - "$WORK/sixDoFQuasiNewton" <<'PY' || fail "2 ranks differ from serial"
import sys
import numpy as np
import swimfoam
par = swimfoam.read_table("postProcessing/swimmerMotion/0/body.dat")
ser = swimfoam.read_table(f"{sys.argv[1]}/postProcessing/swimmerMotion/0/body.dat")
tol = swimfoam.scalar("constant/dynamicMeshDict", "swimmerMotionCoeffs/body/coupling/tolerance")
n = par.rows()
t = par["time"]
assert n == 4 and np.allclose(t, ser["time"][:n], rtol=0, atol=1e-12)
assert (par["couplingResidual"] <= tol).all(), "2 ranks: not converged"
# Both converged to the tolerance: their accelerations within 2 tol of each
# other, their speeds within the integral of that
da = abs(par["acceleration"] - ser["acceleration"][:n])
dv = abs(par["speed"] - ser["speed"][:n])
print(f"2 ranks vs serial: max |da| = {da.max():.2e} m/s^2 (2 tol {2*tol:.0e}),"
      f" max |dv| = {dv.max():.2e} m/s (2 tol t {2*tol*t[-1]:.0e})")
assert (da <= 2*tol).all() and (dv <= 2*tol*t).all()
PY
pass "2 ranks follow serial"

echo "run time $((SECONDS - start)) s"
