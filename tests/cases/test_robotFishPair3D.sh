#!/usr/bin/env bash
# Two 3D robotic fish in line (schools/robotFishPair3D: robotFish3D's
# snappyHexMesh block copied per robot, its wall patch renamed, both merged
# into one background following the leader), five fixed steps:
# - the mesh holds two blocks alike, the follower's 0.6 m behind the
#   leader's, and zoneID 0, 1, 2;
# - in phase, both robots move, each where its own body state says: every
#   point of each robot's surface sits where the closed-form body wave
#   (Gong et al. 2024 Eq. 3, an independent implementation) at its own
#   snout plus its own surge displacement put it;
# - swimPerfLeader and swimPerfFollower each report their own robot's force
#   (the one in its body.dat; in phase the two differ);
# - with the leader held rigid (no body wave: a still obstacle 1 BL ahead)
#   the follower swims as the robot alone (Allrun -solo) does: its blocks
#   sit alike in the background's cells (30 core cells further back), so
#   its force is the solo's at every step to 1e-2 of the largest (linear
#   solvers converged to 1e-10; 4.3e-3 found in the impulsive second step,
#   1e-4 from the third on, the robot alone 0.6 m further back 4e-5); in
#   phase it differs by 0.3 (the leader's body wave reaches it through the
#   pressure at once), which shows the check sees the leader.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/schools/robotFishPair3D"
steps=5
dt=0.002

fixedSteps() {
    setControl "adjustTimeStep no" "deltaT $dt" \
               "endTime $("$SWIMFOAM_PYTHON" -c "print($steps*$dt)")" \
               "writeControl timeStep" "writeInterval $steps" "writePrecision 17" \
               "writeFormat ascii"
}

freshCase "$tutorial" robotFishPair3DSolo
./Allclean > /dev/null
./Allrun -meshOnly -solo > log.Allrun 2>&1 || { tail log.Allrun; fail "solo mesh"; }
fixedSteps
convergedSolvers 1e-10 "(U|k|epsilon).*"
run overPimpleDyMFoam
solo=$PWD

freshCase "$tutorial" robotFishPair3D
./Allclean > /dev/null
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "pair mesh"; }
grep -q "Mesh OK" log.checkMesh || fail "checkMesh of the merged mesh"
"$SWIMFOAM_PYTHON" - <<'PY' || fail "pair mesh"
import numpy as np
from swimfoam.fields import mesh_cells, read_scalar_list, read_vector_list, zone_points
mesh = "constant/polyMesh"
n = mesh_cells(mesh)
zone = read_scalar_list("0/zoneID")
counts = [int((zone == k).sum()) for k in (0, 1, 2)]
print(f"{n} cells: background {counts[0]}, leader's block {counts[1]}, "
      f"follower's block {counts[2]}")
assert counts[1] == counts[2] > 0 and sum(counts) == n
X = read_vector_list(f"{mesh}/points")
lead, follow = (X[zone_points(mesh, z)] for z in ("leaderBlock", "followerBlock"))
key = lambda Y: Y[np.lexsort(np.round(Y, 9).T[::-1])]
shift = np.abs(key(follow) - key(lead + (0.6, 0, 0))).max()
print(f"the follower's block is the leader's 0.6 m further in x to {shift:.1e} m")
assert shift < 1e-9
PY
pass "mesh: the follower's block the leader's 0.6 m behind; zoneID 0, 1, 2; checkMesh OK"
fixedSteps
pair=$PWD
cp -r "$pair" "$WORK/robotFishPair3DRigidLeader"

run overPimpleDyMFoam
end=$(ls -d 0.[0-9]* | sort -g | tail -1)
run surfaceMeshExtract -patches '(leader follower)' -latestTime robots.obj
"$SWIMFOAM_PYTHON" - "$end" <<'PY' || fail "robots' surfaces or swimPerf"
import sys, numpy as np, foamio, swimfoam, fishoutline
end = sys.argv[1]
t = float(end)
kin = "constant/dynamicMeshDict"
X0 = foamio.read_vector_list("constant/polyMesh/points")
P = foamio.read_vector_list(f"{end}/polyMesh/points")
label = {tuple(p): i for i, p in enumerate(P)}
S = np.array([[float(v) for v in l.split()[1:4]]
              for l in open("robots.obj") if l.startswith("v ")])
idx = np.array([label[tuple(p)] for p in S])
X, P = X0[idx], P[idx]
behind = X[:, 0] > 0.45          # the follower's surface (x in [0.6, 0.9])
r = 1 - 1/(1 + 10*t)             # the rational ramp, rate 10
forces = {}
for swimmer, mine in (("leader", ~behind), ("follower", behind)):
    entry = f"swimmerMotionCoeffs/swimmers/{swimmer}/kinematics"
    snout = swimfoam.vector(kin, f"{entry}/origin")[0]
    env = swimfoam.value(kin, f"{entry}/envelope")
    assert env.split()[0] == "polynomial", env
    pos = swimfoam.scalar(f"{end}/uniform/swimmerBodyState_{swimmer}", "position")
    h = fishoutline.lateral_shift(X[mine, 0] - snout, t, 0.3, 0.285, 1, (0.02, -0.08, 0.16), r)
    D = np.zeros((mine.sum(), 3))
    D[:, 1] = h
    D[:, 0] = -pos              # surge along (-1 0 0)
    err = np.abs(P[mine] - (X[mine] + D)).max()
    print(f"{swimmer}: snout at {snout:g} m, {mine.sum()} surface points, tail "
          f"{np.abs(h).max():.6f} m, surge {-pos:.3e} m; max |moved - closed form| {err:.2e} m")
    assert np.abs(h).max() > 1e-4 and pos != 0, "robot hardly moved"
    assert err < 1e-9
    body = swimfoam.body_history(".", swimmer)
    perf = swimfoam.read_table(f"postProcessing/swimPerf{swimmer.capitalize()}/0/"
                               "swimmingPerformance.dat")
    # swimPerf's first row is t = 0, before the first step
    steps = perf["time"] > 0
    assert body.rows() == steps.sum() == 5, (body.rows(), steps.sum())
    assert np.abs(perf["time"][steps] - body["time"]).max() < 1e-12
    d = np.abs(perf["F"][steps] - body["F"]).max()/np.abs(body["F"]).max()
    print(f"  swimPerf{swimmer.capitalize()} against its body.dat: F differs by {d:.1e}")
    assert d < 1e-6
    forces[swimmer] = body["F"]
# Each block is carried by its own robot's surge, the background by the
# leader's (follow leader): the x displacement of every point
from swimfoam.fields import zone_points
X0all = foamio.read_vector_list("constant/polyMesh/points")
dx = foamio.read_vector_list(f"{end}/polyMesh/points")[:, 0] - X0all[:, 0]
inBlock = {s: zone_points("constant/polyMesh", f"{s}Block") for s in ("leader", "follower")}
background = ~(inBlock["leader"] | inBlock["follower"])
surge = {s: -swimfoam.scalar(f"{end}/uniform/swimmerBodyState_{s}", "position")
         for s in ("leader", "follower")}
for part, mask, expected in (("leader's block", inBlock["leader"], surge["leader"]),
                             ("follower's block", inBlock["follower"], surge["follower"]),
                             ("background", background, surge["leader"])):
    e = np.abs(dx[mask] - expected).max()
    print(f"{part}: {mask.sum()} points moved by {expected:.6e} m in x to {e:.1e} m")
    assert e < 1e-15 + 1e-9*abs(expected)
assert abs(surge["leader"] - surge["follower"]) > 1e-3*abs(surge["leader"]), surge
apart = np.abs(forces["leader"] - forces["follower"]).max()/np.abs(forces["leader"]).max()
print(f"in phase, leader and follower forces differ by {apart:.2f} of the largest")
assert apart > 1e-2, "the two swimPerf would not tell the robots apart"
PY
pass "in phase: each robot's surface = closed-form wave at its snout + its surge; each swimPerf its own robot"

cd "$WORK/robotFishPair3DRigidLeader"
setEntry constant/dynamicMeshDict swimmerMotionCoeffs/swimmers/leader/kinematics/envelope \
    "polynomial ((0 0))"
convergedSolvers 1e-10 "(U|k|epsilon).*"
run overPimpleDyMFoam
"$SWIMFOAM_PYTHON" - "$solo" "$pair" <<'PY' || fail "follower behind a rigid leader against the solo"
import sys, numpy as np, swimfoam
solo = swimfoam.body_history(sys.argv[1], "leader")["F"]
follower = swimfoam.body_history(".", "follower")["F"]
inPhase = swimfoam.body_history(sys.argv[2], "follower")["F"]
scale = np.abs(solo).max()
d = np.abs(follower - solo).max()/scale
dPhase = np.abs(inPhase - solo).max()/scale
print(f"{len(solo)} steps, force scale {scale:.3e} N; follower behind the rigid leader "
      f"against the solo: {d:.1e}; behind the undulating leader: {dPhase:.1e}")
assert len(solo) == len(follower) == 5
assert d < 1e-2
assert dPhase > 1e-1
PY
pass "behind a rigid leader the follower swims as the solo robot (1e-2)"
