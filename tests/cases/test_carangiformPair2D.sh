#!/usr/bin/env bash
# The pair tutorial (schools/carangiformPair2D: two swimmers of one
# swimmerMotion, each in its own overset C-grid, surge bodies, the
# background following their centroid) for a few fixed time steps:
#  (a) side by side, the follower the leader's mirror image about y = 0,
#      in phase: the lateral forces on the two bodies are mirror images and
#      the axial forces and speeds equal, to the linear solvers' tolerance;
#      finRegionLoads with 'swimmer follower' sums to the follower's force
#      (OpenFOAM's forces on its patch) in the follower's mirrored frame;
#  (b) bad swimmer entries stop at the start with an error naming the
#      dictionary and keyword: a cellZone of two swimmers, zones sharing
#      points, a body patch not on its swimmer's zone, a shared entry in a
#      swimmer's dictionary, 'follow true' or an unknown swimmer to follow,
#      a swimmingPerformance on another swimmer's patch, a finRegionLoads
#      and a swimmingPerformance without 'swimmer'; swimKinematicsPreview
#      (one swimmer's kinematics) on a school; and a block leaving the
#      background stops the run naming its swimmer;
#  in line: test_carangiformPair2DInLine.sh.
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/pairCase.sh"

# (a) side by side, mirrored, in phase; the follower's loads by region
prepare sideBySide carangiformPairSide
setEntry system/controlDict functions/finLoadsFollower \
    "{ type finRegionLoads; libs (swimFunctionObjects); swimmer follower;
       patches (follower); rhoInf 1; chordwise { bins 2; } spanwise { bins 1; } }"
run overPimpleDyMFoam
"$SWIMFOAM_PYTHON" - <<'PY' || fail "(a) the mirrored pair's forces are not mirror images"
from mirrorPair import mirror_differences
d = mirror_differences("leader", "follower")
# the lateral force is not zero (it would be mirror-symmetric trivially)
assert d["lateralShare"] > 0.1
# The two halves of the mesh are mirror images point for point, but their
# cells are numbered differently, so the linear solvers' iterates differ
# in round-off and stop at different points within their tolerance
# (1e-12 absolute here): measured axial 1.1e-12, lateral 5.1e-11, speed
# 1.5e-11 of the largest force and speed
assert d["axial"] < 1e-9 and d["lateral"] < 1e-9 and d["speed"] < 1e-9
PY
pass "(a) side by side, mirrored: lateral forces mirror images, axial forces and speeds equal"
"$SWIMFOAM_PYTHON" - <<'PY' || fail "(a) finRegionLoads does not report the follower's loads"
import numpy as np, swimfoam
r = swimfoam.read_table("postProcessing/finLoadsFollower/0/regionLoads.dat")
f = swimfoam.read_table("postProcessing/forces_follower/0/force.dat")
regions = sorted({n.split("_")[0] for n in r.names if n != "time"})
assert len(regions) == 2 and np.array_equal(r["time"], f["Time"]), (regions, r.rows())
total = lambda c: sum(r[f"{g}_{p}_{c}"] for g in regions for p in ("Fp", "Fv"))
# the follower's frame: xi along x, its lateral axis eta along -y (mirrored)
scale = np.abs(f.array("total_x", "total_y")).max()
dx = np.abs(total("xi") - f["total_x"]).max()/scale
dy = np.abs(total("eta") + f["total_y"]).max()/scale
print(f"follower's regions against its forces: xi {dx:.1e}, eta {dy:.1e}")
assert dx < 1e-12 and dy < 1e-12
PY
pass "(a) finRegionLoads with 'swimmer follower': the follower's loads in its frame"

# (b) bad entries: each stops the motion solver's construction (from time 0)
setControl "startFrom startTime"
coeffs=swimmerMotionCoeffs
# expectError NAME TEXT... : moveDynamicMesh (or $APP) fails and its log
# holds every TEXT
expectError() {
    local name=$1; shift
    if "${APP:-moveDynamicMesh}" > "log.bad.$name" 2>&1; then fail "(b) $name: accepted"; fi
    for text in "$@"; do
        grep -qF -- "$text" "log.bad.$name" \
            || { tail -20 "log.bad.$name" >&2; fail "(b) $name: no '$text'"; }
    done
}
cp constant/dynamicMeshDict "$WORK/pair.dynamicMeshDict"
restore() { cp "$WORK/pair.dynamicMeshDict" constant/dynamicMeshDict; }

setEntry constant/dynamicMeshDict $coeffs/swimmers/follower/cellZone leaderBlock
expectError duplicateZone "Keyword 'cellZone' in dictionary" "swimmers.follower" \
    "cellZone 'leaderBlock' is the zone of swimmer 'leader' already"
restore
cat > system/topoSetDict.overlap <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }
actions
(
    { name overlap; type cellSet; action new; source zoneToCell; zone leaderBlock; }
    { name overlapZone; type cellZoneSet; action new; source setToCellZone; set overlap; }
);
EOF
cp -r constant/polyMesh "$WORK/pair.polyMesh"
run topoSet -dict system/topoSetDict.overlap
setEntry constant/dynamicMeshDict $coeffs/swimmers/follower/cellZone overlapZone
setEntry constant/dynamicMeshDict $coeffs/swimmers/follower/bodyPatches "(leader)"
expectError sharedPoints "Keyword 'cellZone' in dictionary" "swimmers.follower" \
    "cellZone 'overlapZone' shares" "points with the cellZone 'leaderBlock' of swimmer 'leader'"
restore
rm -rf constant/polyMesh && cp -r "$WORK/pair.polyMesh" constant/polyMesh
setEntry constant/dynamicMeshDict $coeffs/swimmers/follower/bodyPatches "(leader)"
expectError patchOutside "Keyword 'bodyPatches' in dictionary" "swimmers.follower" \
    "of the moved cellZone 'followerBlock'"
restore
setEntry constant/dynamicMeshDict $coeffs/swimmers/leader/rhoInf 1
expectError sharedEntryInSwimmer "rhoInf" "swimmers.leader"
restore
setEntry constant/dynamicMeshDict $coeffs/follow true
expectError followTrue "Keyword 'follow' in dictionary" "with 2 swimmers" "centroid"
restore
setEntry constant/dynamicMeshDict $coeffs/follow nobody
expectError followUnknown "Keyword 'follow' in dictionary" "no swimmer 'nobody'"
restore
setEntry system/controlDict functions/swimPerfLeader/finPatches "(follower)"
APP=overPimpleDyMFoam expectError performanceOthersPatches \
    "Keyword 'finPatches' in dictionary" "swimPerfLeader" \
    "are not body patches of swimmer 'leader'"
setEntry system/controlDict functions/swimPerfLeader/finPatches "(leader)"
foamDictionary system/controlDict -entry functions/finLoadsFollower/swimmer -remove > /dev/null
APP=overPimpleDyMFoam expectError regionLoadsWithoutSwimmer \
    "Keyword 'swimmer' missing in dictionary" "finLoadsFollower"
setEntry system/controlDict functions/finLoadsFollower/swimmer follower
foamDictionary system/controlDict -entry functions/swimPerfLeader/swimmer -remove > /dev/null
APP=overPimpleDyMFoam expectError performanceWithoutSwimmer "Keyword 'swimmer' missing in dictionary" \
    "swimPerfLeader" "(leader follower)"
setEntry system/controlDict functions/swimPerfLeader/swimmer leader
# each block is checked on its own: the follower, carried out of the
# background (2 m in one step), stops the run naming it
setEntry constant/dynamicMeshDict $coeffs/swimmers/follower/body \
    "{ type prescribed; speed constant 400; direction (0 1 0); }"
APP=overPimpleDyMFoam expectError followerLeaves "swimmerMotion:follower" \
    "the moving overset block would leave the background mesh"
restore
# the kinematics utilities read one swimmer: a school is named
APP=swimKinematicsPreview expectError previewOfSchool "Keyword 'swimmers' in dictionary" \
    "a school of swimmers" "-dict"
pass "(b) bad swimmer entries are errors naming the dictionary and keyword"
