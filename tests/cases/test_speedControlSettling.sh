#!/usr/bin/env bash
# The speed controller holds its command on the 2D carangiform swimmer
# (tutorial control/carangiformSpeed, its mesh, gains and limits): from rest
# to the tutorial's first command, 0.3 m/s, for 10 s. The tutorial's README
# states for this stretch a settling time of 7.0 s to the band of +-2 % of
# the command (the period-mean speed, the mean over the last period 1/f)
# and a steady error below 1 %: checked here against the band itself (the
# period mean inside +-2 % from at most 7.5 s on to the end, and within 1 %
# over the last 2 s), and the applied frequency inside the controller's
# limits throughout.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/control/carangiformSpeed"

freshCase "$tutorial" carangiformSpeedSettling
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
setControl "endTime 10" "writeControl runTime" "writeInterval 5"
setEntry constant/dynamicMeshDict swimmerMotionCoeffs/controller/speed "constant 0.3"
run overPimpleDyMFoam

"$SWIMFOAM_PYTHON" - <<'PY' || fail "the commanded speed not reached and held"
import numpy as np, swimfoam
c = swimfoam.read_table("postProcessing/swimmerMotion/0/control.dat")
ctrl = swimfoam.Dictionary("constant/dynamicMeshDict", "swimmerMotionCoeffs/controller")
lo, hi = ctrl.scalar("min"), ctrl.scalar("max")
t, U, f = c["time"], c["speed"], c["frequency"]
mean = swimfoam.trailing_means(t, U, 1/f)
command, band = 0.3, 0.02*0.3
outside = np.flatnonzero(~(np.abs(mean - command) <= band))
settled = t[outside[-1] + 1] if len(outside) else t[0]
last = t >= t[-1] - 2
error = np.mean(mean[last] - command)/command
print(f"to t = {t[-1]:.3f} s ({len(t)} decisions): period-mean speed within +-2 % of {command} m/s "
      f"from t = {settled:.2f} s, error over the last 2 s {100*error:+.2f} %, "
      f"applied frequency {f.min():.4f} to {f.max():.6f} Hz (limits {lo:g}, {hi:g})")
assert t[-1] > 9.9 and settled <= 7.5 and abs(error) < 0.01
assert f.min() >= lo - 1e-12 and f.max() <= hi + 1e-12
PY
pass "speedPI reaches 0.3 m/s within +-2 % by 7.5 s and holds it, inside its limits"
