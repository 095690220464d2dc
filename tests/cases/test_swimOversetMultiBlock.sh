#!/usr/bin/env bash
# swimFoam's overset stencil with three zones: the tethered foil's background,
# its moving C-grid block, and a second, static C-grid block shifted by
# (0.4, 0.2) so that the two blocks overlap and each foil lies partly in the
# other's block (moveDynamicMesh, 10 steps of the travelling wave):
# - no orphans; every hole is a cell whose centre lies inside a foil of
#   another zone and every such cell is a hole (independent crossing-number
#   test against each foil's outline), in all three zones; the background
#   cells that a foil's surface passes through (a sample of its faces in
#   their boxes) are acceptors (surfaceCells acceptor: the block cells
#   that the other foil crosses have no independent box test);
# - serial, 2 ranks (simple along x) and 3 ranks (along y) give the same
#   donors for every acceptor and the same weights to 1e-12.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/tethered/undulatingFoil2D"

freshCase "$tutorial" swimOversetMulti
./Allclean > /dev/null 2>&1 || true
for e in "adjustTimeStep no" "deltaT 0.002" "endTime 0.02" "writeControl timeStep" \
         "writeInterval 10" "writeFormat ascii" "writePrecision 17"; do
    set -- $e
    setEntry system/controlDict "$1" "$2"
done
setEntry system/controlDict functions "{}"
setEntry system/controlDict libs "(overset swimOverset)"
foamDictionary system/fvSchemes -entry oversetInterpolation -set \
    "{ method swimOverset; log true; writeStencil true; checkTracking true;
       surfaceCells acceptor; }" > /dev/null

# The background, block 1 (region foil, as the tutorial's Allrun), block 2
run swimFoilCGrid
run blockMesh
meshCells() { "$SWIMFOAM_PYTHON" -c 'import swimfoam; print(swimfoam.mesh_cells("constant/polyMesh"))'; }
nBackground=$(meshCells)
run mergeMeshes . . -addRegion foil -overwrite
rm -rf constant/foil
mkdir -p block2/system block2/constant
cp system/controlDict system/fvSchemes system/fvSolution block2/system/
# Its wall gets a name of its own: swimmerMotion moves block 1's foil only
LOGSUFFIX=.block2 run swimFoilCGrid --output block2/constant/polyMesh --wall-name foil2
run transformPoints -case block2 -translate '(0.4 0.2 0)'
# ... and the fields' foil conditions serve both walls (decomposePar reads them)
for f in 0.orig/*; do
    # a condition of its own for foil (not one of a "pattern" entry)
    if foamDictionary "$f" -entry boundaryField -keywords | grep -qx foil; then
        setVariable "$f" boundaryField/foil2 "$(foamDictionary "$f" -entry boundaryField/foil -value)"
    fi
done
LOGSUFFIX=.block2 run mergeMeshes . block2 -overwrite
rm -rf block2 constant/polyMesh/sets
"$SWIMFOAM_PYTHON" -c 'import swimfoam, sys; sys.exit("foil2" not in swimfoam.fields.read_boundary("constant/polyMesh/boundary"))' \
    || fail "the merged mesh has no patch foil2"
nCells=$(meshCells)

# Zones by cell ranges (mergeMeshes appends the added mesh's cells): zoneID
# 0, 1, 2 and the cellZone of the moving block 1
"$SWIMFOAM_PYTHON" - "$nBackground" "$nCells" <<'PY' || fail "zoneID or the block's zone not set"
import sys
nb, n = int(sys.argv[1]), int(sys.argv[2])
n1 = (n - nb)//2
zone = [0]*nb + [1]*n1 + [2]*(n - nb - n1)
import swimfoam
swimfoam.foam_dictionary("0.orig/zoneID", "-disableFunctionEntries", "-entry",
                         "internalField", "-set", "nonuniform List<scalar> %d(%s)"
                         % (n, " ".join(str(z) for z in zone)))
labels = " ".join(str(i) for i in range(nb, nb + n1))
open("system/topoSetDict.multi", "w").write(f"""FoamFile {{ version 2.0; format ascii; class dictionary; object topoSetDict; }}
actions
(
    {{ name foilBlock; type cellSet; action new; source labelToCell; value ({labels}); }}
    {{ name foilBlock; type cellZoneSet; action new; source setToCellZone; set foilBlock; }}
);
""")
PY
run topoSet -dict system/topoSetDict.multi
rm -rf 0 && cp -r 0.orig 0
base="$WORK/swimOversetMulti.base"
rm -rf "$base" && cp -r . "$base"

run moveDynamicMesh
"$SWIMFOAM_PYTHON" - <<'PY' || fail "orphans or untracked donors"
import swimfoam
t = swimfoam.read_series(".", "swimOverset", "stencil.dat")
rows = [[int(t[c][i]) for c in ("holes", "acceptors", "orphans", "tracked")] for i in range(t.rows())]
print(f"{len(rows)} updates; holes/acceptors/orphans/tracked first {rows[0]}, last {rows[-1]}")
assert len(rows) >= 10 and all(r[2] == 0 for r in rows)
PY
pass "three zones, two overlapping blocks: no orphans, tracking = scratch"

run postProcess -func writeCellCentres -time 0.02
"$SWIMFOAM_PYTHON" - <<'PY' || fail "holes differ from the cells inside the other zones' foils"
import numpy as np, foamio, stencilio
types = stencilio.read_scalar_field("0.02/cellTypes")
zone = stencilio.read_scalar_field("0.02/zoneID").astype(int)
C = foamio.read_vector_list("0.02/C")
X = foamio.read_vector_list("0.02/polyMesh/points")
faces = stencilio.read_faces("constant/polyMesh/faces")
owner = stencilio.read_label_list("constant/polyMesh/owner")
neighbour = stencilio.read_label_list("constant/polyMesh/neighbour")
expected = np.zeros(len(C), bool)
crossed = np.zeros(len(C), bool)
for body, patch in ((1, "foil"), (2, "foil2")):
    start, n = stencilio.patch_range("constant/polyMesh/boundary", patch)
    ids = list(range(start, start + n))
    assert all(zone[owner[i]] == body for i in ids)
    inside = stencilio.inside_outline(C, X, faces, ids) & (zone != body)
    expected |= inside
    crossed |= stencilio.surface_sample_cells(X, faces, owner, neighbour, ids, zone == 0)
    print(f"foil of zone {body}: {len(ids)} wall faces, cells of other zones inside: "
          + ", ".join(f"zone {z} {np.sum(inside & (zone == z))}" for z in range(3)))
holes = types == 2
print(f"holes {holes.sum()} (per zone {[int(np.sum(holes & (zone == z))) for z in range(3)]}), "
      f"differing from the inside test: {(holes != expected).sum()}")
assert all(np.sum(holes & (zone == z)) > 0 for z in range(3))
assert np.array_equal(holes, expected)
# the background's cells (boxes) that a foil's surface passes through and
# that are not holes are acceptors (surfaceCells acceptor)
crossed &= ~holes
print(f"background cells crossed by a foil's surface, not holes: {crossed.sum()}, "
      f"acceptors among them: {np.sum(crossed & (types == 1))}")
assert crossed.sum() > 0 and (types[crossed] == 1).all()
PY
pass "holes = the cells inside another zone's foil, in all three zones"

stencilDecompositions moveDynamicMesh "$base" 0.02
pass "three zones on 1, 2 and 3 ranks: same donors, weights to 1e-12"
