#!/usr/bin/env bash
# The cownose ray free in surge, sway and yaw (Allrun -planar: sixDoF with
# plane and axis constraints) for a few fixed steps of the forward gait and
# of the left-turn gait (the left fin's wave reversed, as Allrun -turn
# sets it), from rest with a short ramp: the turn gait's yaw moment about
# the centre of mass and its yaw rate are positive (z up: a left turn, the
# right fin's thrust ahead, the left fin's astern, Bianchi et al. 2021 Fig. 14), and
# the forward gait's, zero by the ray's mirror symmetry, stay below 1e-3 of
# the turn gait's after the start-up transient (t > 0.1 s; measured 4.8e-6
# and 1.2e-6 with the surface cells as holes, the default). The mesh is
# mirror-symmetric about the ray's mid-plane y = 0 (the block meshed in one
# half and mirrored, README): every point's mirror image is a point of the
# mesh to round-off (with the whole block snapped at once, 7 mm off, and the
# moment 6 % of the turn's).
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/selfPropelled/cownoseRay"
steps=16
dt=0.01

freshCase "$tutorial" cownoseRayPlanar
./Allclean > /dev/null
./Allrun -planar -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
"$SWIMFOAM_PYTHON" - <<'PY' || fail "mesh not mirror-symmetric about y = 0"
import numpy as np
from swimfoam.fields import read_vector_list
X = read_vector_list("constant/polyMesh/points")
# each point's partner: the point whose coordinates, rounded to 1e-9 m, are
# its mirror image's (np.round is odd, so a pair rounds alike unless a
# coordinate sits at a rounding boundary: those looked up among all points)
key = {tuple(k): i for i, k in enumerate(np.round(X/1e-9).astype(np.int64))}
M = X*[1, -1, 1]
partner = np.array([key.get(tuple(k), -1)
                    for k in np.round(M/1e-9).astype(np.int64)])
for i in np.flatnonzero(partner < 0):
    partner[i] = np.argmin(((X - M[i])**2).sum(1))
worst = np.sqrt(((X[partner] - M)**2).sum(1)).max()
print(f"{len(X)} points; largest distance from a point's mirror image to its "
      f"partner {worst:.2e} m")
assert worst < 1e-12, worst
PY
pass "mesh mirror-symmetric about the ray's mid-plane"
setControl "adjustTimeStep no" "deltaT $dt" "endTime $("$SWIMFOAM_PYTHON" -c "print($steps*$dt)")" \
           "writeControl timeStep" "writeInterval $steps"
# Full amplitude from t = 0.05 s on
setEntry constant/dynamicMeshDict swimmerMotionCoeffs/kinematics/ramp/duration 0.05
turnCase="$WORK/cownoseRayTurn"
rm -rf "$turnCase"
cp -r . "$turnCase"
run overPimpleDyMFoam
(
    cd "$turnCase" || exit 1
    setEntry constant/dynamicMeshDict swimmerMotionCoeffs/kinematics/leftFin "{ phase 0; waveDirection -1; }"
    run overPimpleDyMFoam
) || fail "turn gait run"

"$SWIMFOAM_PYTHON" - "$PWD" "$turnCase" "$tutorial" <<'PY' || fail "yaw moments"
import sys, numpy as np
sys.path.insert(0, sys.argv[3])
import plotYaw
fwd, turn = plotYaw.analyse(sys.argv[1]), plotYaw.analyse(sys.argv[2])
assert not fwd["turn"] and turn["turn"], "gaits not as set"
late = lambda run: run["Mz"][run["t"] > 0.1]
Mt, Mf = late(turn), late(fwd)
wt, wf = turn["body"][-1, 4], fwd["body"][-1, 4]
print(f"turn gait: mean M_z over t > 0.1 s {Mt.mean():.4g} N m (min {Mt.min():.4g}), "
      f"yaw rate at the end {wt:.4g} rad/s")
print(f"forward gait: largest |M_z| over t > 0.1 s {np.abs(Mf).max():.3g} N m "
      f"({np.abs(Mf).max()/Mt.mean():.2e} of the turn's mean), "
      f"yaw rate {wf:.3g} rad/s ({abs(wf/wt):.2e} of the turn's)")
assert Mt.mean() > 0.05 and Mt.min() > 0 and wt > 0, "the turn gait does not turn left"
assert np.abs(Mf).max() < 1e-3*Mt.mean(), "forward gait yaws"
assert abs(wf) < 1e-3*abs(wt), "forward gait yaws"
PY
pass "turn gait yaws left, forward gait does not"

# plotYaw reads the body's placement from body.dat (translation, rotation)
# and differentiates the yaw angle: at the last written time they equal the
# sixDoF state written there (swimmerBodyState, an IOdictionary read by
# foamDictionary): the centre of mass, the orientation's yaw angle, and the
# yaw rate omega = Q (I^-1 pi) from the body-frame angular momentum pi (to
# 2 %, or 1e-5 rad/s: the forward gait's, zero by symmetry, is 1e-6 rad/s)
"$SWIMFOAM_PYTHON" - "$PWD" "$turnCase" "$tutorial" <<'PY' || fail "body.dat placement"
import os, sys, numpy as np, swimfoam
sys.path.insert(0, sys.argv[3])
import plotYaw
for case in sys.argv[1:3]:
    run = plotYaw.analyse(case)
    last = max((d for d in os.listdir(case) if d.replace(".", "", 1).isdigit()),
               key=float)
    state = swimfoam.Dictionary(os.path.join(case, last, "uniform", "swimmerBodyState"))
    body = swimfoam.Dictionary(os.path.join(case, "constant", "dynamicMeshDict"),
                               "swimmerMotionCoeffs/body")
    t, cx, cy, cz, rate, yaw = run["body"][-1]
    assert abs(t - state.scalar("time")) < 1e-9, (t, last)
    c = np.array(state.vector("centreOfRotation"))
    Q = np.array(state.vector("orientation")).reshape(3, 3)
    pi = np.array(state.vector("angularMomentum"))
    omega = Q @ (pi/np.array(body.vector("momentOfInertia")))
    yawState = np.arctan2(Q[1, 0], Q[0, 0])
    print(f"{os.path.basename(case)}: centre of mass off by "
          f"{np.abs([cx, cy, cz] - c).max():.2e} m, yaw off by {abs(yaw - yawState):.2e} rad, "
          f"yaw rate {rate:.5g} against the state's {omega[2]:.5g} rad/s")
    assert np.abs([cx, cy, cz] - c).max() < 1e-9
    assert abs(yaw - yawState) < 1e-10
    assert abs(rate - omega[2]) < max(0.02*abs(omega[2]), 1e-5), (rate, omega)
PY
pass "body.dat's placement equals the sixDoF state; the yaw rate its angular velocity"
