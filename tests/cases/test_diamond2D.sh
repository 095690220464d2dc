#!/usr/bin/env bash
# The diamond of four (schools/diamond2D: four swimmers of one
# swimmerMotion, each in its own overset C-grid, surge bodies, the
# background following their centroid) for a few fixed time steps, the
# three followers' beats 90 degrees behind the leader's (-phase 90):
#  - the four bodies swim: each has a body history and a swimmingPerformance
#    row per step, the followers' phase lag as given;
#  - the leader and the trailer rigid (no body wave) on the centre line, the
#    whole school is mirror-symmetric about y = 0: the lower and the upper
#    swimmer (mirror images, in phase) have axial forces and speeds equal
#    and lateral forces opposite, to the linear solvers' tolerance (OpenFOAM's
#    forces on their patches);
#  - swimWakePlot --swimmer NAME: the picture's window follows the named
#    swimmer of the school; an unknown name stops with an error naming it.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/schools/diamond2D"
steps=10
dt=0.005
swimmers="leader lower upper trailer"

freshCase "$tutorial" diamond2D
./Allrun -phase 90 -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
setControl "adjustTimeStep no" "deltaT $dt" "endTime $(python3 -c "print($steps*$dt)")" \
           "writeControl timeStep" "writeInterval $steps" "writePrecision 17"
for s in $swimmers; do
    setEntry constant/dynamicMeshDict swimmerMotionCoeffs/swimmers/$s/kinematics/ramp/duration 0.02
    setEntry system/controlDict functions/forces_$s \
        "{ type forces; libs (forces); patches ($s); rho rhoInf; rhoInf 1; CofR (0 0 0); }"
done
for s in leader trailer; do
    setEntry constant/dynamicMeshDict swimmerMotionCoeffs/swimmers/$s/kinematics/envelope \
        "polynomial ((0 0))"
done
convergedSolvers 1e-12
run overPimpleDyMFoam

"$SWIMFOAM_PYTHON" - "$steps" $swimmers <<'PY' || fail "the four swimmers"
import sys, numpy as np, swimfoam
steps, names = int(sys.argv[1]), sys.argv[2:]
motion = swimfoam.Dictionary("constant/dynamicMeshDict", "swimmerMotionCoeffs/swimmers")
assert motion.keywords() == names, motion.keywords()
for s in names:
    b = swimfoam.body_history(".", s)
    p = swimfoam.read_series(".", "swimPerf" + s[0].upper() + s[1:], "swimmingPerformance.dat")
    # swimmingPerformance has a row at t = 0 too
    assert b.rows() == p.rows() - 1 == steps and np.isfinite(b["F"]).all(), (s, b.rows(), p.rows())
    lag = motion.sub(s + "/kinematics").scalar("phaseLag") if s != "leader" else 0.0
    assert lag == (0.0 if s == "leader" else 90.0), (s, lag)
print(f"{len(names)} swimmers, {steps} steps each; speeds at the end "
      + ", ".join(f"{s} {swimfoam.body_history('.', s)['speed'][-1]:.3e}" for s in names) + " m/s")
PY
pass "four swimmers, each with its body history and metrics; the followers 90 degrees behind"

"$SWIMFOAM_PYTHON" - <<'PY' || fail "the side swimmers are not mirror images"
from mirrorPair import mirror_differences
d = mirror_differences("lower", "upper")
# not trivially symmetric: the lateral force is not zero
assert d["lateralShare"] > 0.1
# as for the mirrored pair (test_carangiformPair2D): the halves' cells are
# numbered differently, the solvers stop at different iterates within 1e-12
assert d["axial"] < 1e-9 and d["lateral"] < 1e-9 and d["speed"] < 1e-9
PY
pass "leader and trailer rigid: the side swimmers are mirror images"

# swimWakePlot --swimmer: the window follows the named swimmer of the school
for s in leader lower; do
    swimWakePlot --time "$(python3 -c "print($steps*$dt)")" --swimmer $s \
        --data "wake.$s.dat" --output "wake.$s.png" > "log.swimWakePlot.$s" 2>&1 \
        || { tail "log.swimWakePlot.$s"; fail "swimWakePlot --swimmer $s"; }
done
if swimWakePlot --swimmer nobody --output wake.nobody.png > log.swimWakePlot.nobody 2>&1; then
    fail "swimWakePlot --swimmer nobody: accepted"
fi
grep -q "swimWakePlot: --swimmer nobody: no body history" log.swimWakePlot.nobody \
    || fail "swimWakePlot --swimmer nobody: no named error"
"$SWIMFOAM_PYTHON" - <<'PY' || fail "swimWakePlot --swimmer: the window does not follow the swimmer"
import numpy as np, swimfoam
a, b = (swimfoam.read_table(f"wake.{s}.dat") for s in ("leader", "lower"))
x = {s: swimfoam.body_history(".", s)["position"][-1] for s in ("leader", "lower")}
# positions along the swimming direction -x: the picture's u = x + position
expected = x["lower"] - x["leader"]
shift = b["u"] - a["u"]
print(f"window of lower against leader's: shifted by {shift.mean():.6g} m "
      f"(the swimmers' positions differ by {expected:.6g} m)")
assert a.rows() == b.rows() > 1000 and abs(expected) > 1e-3
assert np.abs(shift - expected).max() < 1e-9
PY
pass "swimWakePlot --swimmer: the window follows the named swimmer; an unknown one is named"
