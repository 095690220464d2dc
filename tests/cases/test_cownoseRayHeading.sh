#!/usr/bin/env bash
# The heading controller on the cownose ray (control/cownoseRayHeading: the
# ray's mesh and planar sixDoF body from selfPropelled/cownoseRay, headingPI
# on the fins' amplitude bias with the tutorial's gains), 16 fixed steps
# from rest with a short ramp and the command 20 deg from the start: every
# decision's target bias (control.dat) is the law's (PI and yaw-rate term)
# for the yaw recomputed here from body.dat's rotation matrix, the yaw rate
# written against the yaw's increments (the body's trapezoidal rule); the bias the law sets
# (> 0: the right fin's amplitude 1 + b) turns the ray towards the command
# (a yaw moment about the centre of mass, mean over t > 0.1 s, above
# 0.1 N m and a positive yaw rate; the same ray without a controller, the
# mesh's asymmetry alone, gave 0.0255 N m and 0.016 rad/s; measured 0.158
# N m and 0.066 rad/s).
. "$(dirname "$0")/lib/common.sh"
steps=16
dt=0.01

freshCase "$SWIM_TOP/tutorials/control/cownoseRayHeading" cownoseRayHeading
./Allclean > /dev/null
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
(
    cd turn || exit 1
    setControl "adjustTimeStep no" "deltaT $dt" \
               "endTime $("$SWIMFOAM_PYTHON" -c "print($steps*$dt)")" \
               "writeControl timeStep" "writeInterval $steps"
    setEntry constant/dynamicMeshDict swimmerMotionCoeffs/kinematics/ramp/duration 0.05
    setEntry constant/dynamicMeshDict swimmerMotionCoeffs/writePrecision 17
    setEntry constant/dynamicMeshDict swimmerMotionCoeffs/controller/yaw "constant 20"
    run overPimpleDyMFoam
) || fail "turn run"

"$SWIMFOAM_PYTHON" - "$steps" "$SWIM_TOP/tutorials/selfPropelled/cownoseRay" <<'PY' || fail "headingPI decisions"
import math, sys, numpy as np, swimfoam
steps = int(sys.argv[1])
sys.path.insert(0, sys.argv[2])
import plotYaw
c = swimfoam.Dictionary("turn/constant/dynamicMeshDict", "swimmerMotionCoeffs/controller")
kp, ki, lo, hi = (c.scalar(k) for k in ("kp", "ki", "min", "max"))
kd = c.scalar("kd", 0.0)
body = swimfoam.body_history("turn")
rows = swimfoam.read_table("turn/postProcessing/swimmerMotion/0/control.dat")
t, bT, r = rows["time"], rows["targetBias"], rows["yawRate"]

def yaw(time):
    i = np.flatnonzero(np.abs(body["time"] - time) < 1e-12)
    return math.atan2(body["rotation_yx"][i[0]], body["rotation_xx"][i[0]]) if len(i) else 0.0

# the yaw rate written is the rotation's: the body's Newmark integrator
# (gamma = 1/2) advances the yaw by the trapezoidal rule of the rate,
# psi_n - psi_n-1 = dt (r_n + r_n-1)/2
steps_ = [(yaw(t[i]) - yaw(t[i - 1]), (t[i] - t[i - 1])*(r[i] + r[i - 1])/2)
          for i in range(1, len(t))]
rateError = max(abs(d - trap) for d, trap in steps_)
largest = max(abs(d) for d, _ in steps_)
print(f"yaw rate {r.min():.4g} to {r.max():.4g} rad/s; yaw increments up to {largest:.3g} rad "
      f"against the rate's trapezoidal rule to {rateError:.2g} rad")
assert rateError < 1e-6*largest and np.abs(r).max() > 0.01

# the law (piLoop's): b = clamp(kp e + I - kd r), then I += ki e dt unless b
# is held at a limit by e; e = psi* - psi wrapped to (-pi, pi]
integral, worst = 0.0, 0.0
for i in range(len(t)):
    e = math.remainder(math.radians(20) - yaw(t[i]), 2*math.pi)
    unclamped = kp*e + integral - kd*r[i]
    b = min(max(unclamped, lo), hi)
    if not ((unclamped > hi and e > 0) or (unclamped < lo and e < 0)):
        integral += ki*e*(t[i] - t[i - 1] if i else 0.0)
    worst = max(worst, abs(b - bT[i]))
print(f"{len(t)} decisions to t = {t[-1]:g} s: target bias {bT.min():.6g} to {bT.max():.6g}, "
      f"largest difference from the PI law {worst:.1e}")
assert len(t) == steps and worst < 1e-10 and (bT > 0).all()

turn = plotYaw.analyse("turn")
Mt = turn["Mz"][turn["t"] > 0.1]
wt = turn["body"][-1, 4]
print(f"mean yaw moment about the centre of mass over t > 0.1 s {Mt.mean():.4g} N m, "
      f"yaw rate at the end {wt:.4g} rad/s")
assert Mt.mean() > 0.1 and wt > 0, "the bias does not turn the ray towards the command"
PY
pass "the ray's bias is the PI law's for its yaw and turns it towards the command"
