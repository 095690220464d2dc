#!/usr/bin/env bash
# The 3D self-propelled cownose ray (swimGeometry STL, snappyHexMesh overset
# block merged into the background, swimmerMotion with cownoseRay kinematics
# and a surge body) for a few fixed time steps, serial and on 2 ranks: the
# mesh is valid before and after the motion, body state and forces are
# finite, every point of the ray's surface sits where the closed-form
# cownoseRay arc deformation (an independent implementation below) plus the
# body's surge displacement put it, and 2 ranks reproduce the serial body
# history (positions and speeds; forces within the overset tolerance).
# swimOverset's checkSearch is on: every update's surface samples, the cells
# holding them, the holes and the uncovered cells of the moving fins are
# found again by loops over every cell and sample (the run stops on any
# difference), serial and on 2 ranks.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/selfPropelled/cownoseRay"
steps=4
dt=0.01

freshCase "$tutorial" cownoseRay
./Allclean > /dev/null
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
grep -q "Mesh OK" log.checkMesh || fail "checkMesh of the merged mesh"
# Cell counts from the mesh files: the block's cells are the cellZone rayBlock
cells=$(meshCells)
blockCells=$("$SWIMFOAM_PYTHON" -c '
from swimfoam.fields import read_cell_zones
print(read_cell_zones("constant/polyMesh/cellZones")["rayBlock"].size)') \
    || fail "cell count of the cellZone rayBlock"
pass "mesh: $cells cells, $blockCells in the ray's block; checkMesh OK"

solver=$(foamDictionary -entry application -value system/controlDict)
setControl "adjustTimeStep no" "deltaT $dt" "endTime $("$SWIMFOAM_PYTHON" -c "print($steps*$dt)")" \
           "writeControl timeStep" "writeInterval $steps" "writePrecision 17" \
           "writeFormat ascii"
# The fins at 90 % of their amplitude by the last step (the tutorial ramps
# over half a beat)
setEntry constant/dynamicMeshDict swimmerMotionCoeffs/kinematics/ramp/duration 0.05
# swimFoam's stencil writes its donors at the write times (checked below)
foamDictionary system/fvSchemes -entry oversetInterpolation/writeStencil -add true > /dev/null
foamDictionary system/fvSchemes -entry oversetInterpolation/log -add true > /dev/null
foamDictionary system/fvSchemes -entry oversetInterpolation/checkSearch -add true > /dev/null
rm -rf "$WORK/cownoseRayParallel"
cp -r . "$WORK/cownoseRayParallel"
run "$solver"
end=$(ls -d 0.[0-9]* | sort -g | tail -1)

# The moved mesh
LOGSUFFIX=.moved run checkMesh -time "$end"
grep -q "Mesh OK" log.checkMesh.moved || fail "checkMesh of the moved mesh at $end"
pass "moved mesh at t = $end: checkMesh OK"

# The ray's surface points at the end (full precision), to pick them out
# of the moved mesh (surfaceMeshExtract reads the latest points whatever
# the time selected)
run surfaceMeshExtract -patches '(ray)' -latestTime rayEnd.obj
"$SWIMFOAM_PYTHON" - "$end" <<'PY' || fail "body state or ray surface wrong"
import sys, math, numpy as np, foamio, swimfoam
end = float(sys.argv[1])
rows = swimfoam.read_table("postProcessing/swimmerMotion/0/body.dat")
assert rows.rows() >= 3 and np.isfinite(rows.array()).all(), "non-finite body history"
print(f"{rows.rows()} steps; at t = {rows['time'][-1]:g}: position {rows['position'][-1]:.3e} m, "
      f"speed {rows['speed'][-1]:.3e} m/s, force {rows['F'][-1]:.3e} N "
      f"(pressure {rows['Fpressure'][-1]:.3e}, viscous {rows['Fviscous'][-1]:.3e})")
assert np.abs(rows["F"]).max() > 0, "no force on the ray"

def obj(path):
    return np.array([[float(v) for v in l.split()[1:4]]
                     for l in open(path) if l.startswith("v ")])
# the ray's points in the reference and the moved mesh
X0 = foamio.read_vector_list("constant/polyMesh/points")
P0 = foamio.read_vector_list(f"{sys.argv[1]}/polyMesh/points")
label = {tuple(p): i for i, p in enumerate(P0)}
S = obj("rayEnd.obj")
idx = np.array([label[tuple(p)] for p in S])
X, P = X0[idx], P0[idx]
assert len(X) > 100

pos = swimfoam.scalar(f"{sys.argv[1]}/uniform/swimmerBodyState", "position")

# cownoseRay arc model (doc/kinematics.md), the tutorial's parameters; the
# ray's surface is within innerDistance of itself, so weight 1
f, Lc, Ls, Nc, thetaMax, r0 = 1.0, 0.45, 0.29, 0.3103, math.radians(65), 0.06
Tr = 0.05
r = 1.0 if end >= Tr else 0.5*(1 - math.cos(math.pi*end/Tr))
Phi, w = 2*math.pi*Nc/Lc, 2*math.pi*f
x, y, z = X[:, 0], X[:, 1], X[:, 2]
s = np.abs(y) - r0
kappa = r*thetaMax*np.sin(Phi*x - w*end)/Ls
xb = kappa*s
with np.errstate(divide="ignore", invalid="ignore"):
    sinc = np.where(np.abs(xb) > 1e-8, np.sin(xb)/xb, 1 - xb**2/6)
    vers = np.where(np.abs(xb) > 1e-8, (1 - np.cos(xb))/xb, xb/2)
dOut = s*(sinc - 1) - z*np.sin(xb)
dUp = s*vers - z*(1 - np.cos(xb))
fin = s > 0
D = np.zeros_like(X)
D[fin, 1] = np.sign(y[fin])*dOut[fin]
D[fin, 2] = dUp[fin]
D[:, 0] += -pos     # surge along (-1 0 0)
err = np.abs(P - (X + D)).max()
print(f"ray surface: {len(X)} points, {fin.sum()} on the fins; largest fin "
      f"displacement {np.abs(D[:, 1:]).max():.4f} m, body {-pos:.3e} m; "
      f"max |moved - closed form| = {err:.2e} m")
assert np.abs(D[:, 2]).max() > 0.05, "fins hardly moved"
assert err < 1e-9
PY
pass "body state finite; ray surface = closed-form fin deformation + surge displacement"

# The overset cell types on the ray's default block (which floods v1912's
# inverse-distance stencils): the holes are the background cells whose
# centres lie inside the moved ray surface (an independent ray-parity test
# against rayEnd.obj) and those its surface passes through (a sample of its
# faces in the cell's box), but the few of these that stay acceptors: the
# fins reach to about a background cell from the block's edge, where the
# acceptors round such a hole would take their values from the block's own
# fringe, and the two fringes from each other (the first step diverged).
# Every acceptor has donors, and the acceptors' values do not feed back on
# themselves through other acceptors: the spectral radius of the weights
# from acceptors to acceptors (absolute values) is well below 1 (1.1 with
# all those cells holes: the linear solvers diverge; 0.15 when a stencil's
# face neighbours could be acceptors, 0 now), and no stencil holds an
# acceptor but its donor cell
run postProcess -func writeCellCentres -time "$end"
"$SWIMFOAM_PYTHON" - "$end" <<'PY' || fail "overset cell types wrong on the ray's block"
import sys, numpy as np, foamio, stencilio, swimfoam
end = sys.argv[1]
types = stencilio.read_scalar_field(f"{end}/cellTypes")
zone = stencilio.read_scalar_field(f"{end}/zoneID").astype(int)
C = foamio.read_vector_list(f"{end}/C")
V, F = [], []
for l in open("rayEnd.obj"):
    if l.startswith("v "):
        V.append([float(v) for v in l.split()[1:4]])
    elif l.startswith("f "):
        idx = [int(v.split("/")[0]) - 1 for v in l.split()[1:]]
        F += [(idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1)]
V, F = np.array(V), np.array(F)
a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
lo, hi = V.min(axis=0), V.max(axis=0)
cand = np.flatnonzero((zone == 0) & np.all((C >= lo) & (C <= hi), axis=1))
def crossings(p, d):
    e1, e2 = b - a, c - a
    pv = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, pv)
    ok = np.abs(det) > 1e-300
    tv = p - a
    u = np.einsum("ij,ij->i", tv, pv)/np.where(ok, det, 1)
    qv = np.cross(tv, e1)
    v = (qv @ d)/np.where(ok, det, 1)
    t = np.einsum("ij,ij->i", e2, qv)/np.where(ok, det, 1)
    return np.sum(ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0))
dirs = [np.array(d)/np.linalg.norm(d) for d in ((0.31, 0.52, 0.79), (-0.63, 0.27, 0.73), (0.45, -0.81, 0.38))]
inside = np.zeros(len(C), bool)
for i in cand:
    inside[i] = sum(crossings(C[i], d) % 2 for d in dirs) >= 2
holes = types == 2
X = foamio.read_vector_list(f"{end}/polyMesh/points")
faces = stencilio.read_faces("constant/polyMesh/faces")
owner = stencilio.read_label_list("constant/polyMesh/owner")
neighbour = stencilio.read_label_list("constant/polyMesh/neighbour")
start, n = stencilio.patch_range("constant/polyMesh/boundary", "ray")
near = np.zeros(len(C), bool)
near[cand] = True
near |= (zone == 0) & np.all((C >= lo - 0.1) & (C <= hi + 0.1), axis=1)
crossed = stencilio.surface_sample_cells(X, faces, owner, neighbour, range(start, start + n), near) & ~inside
kept = crossed & ~holes
print(f"background cells in the ray's box {cand.size}, inside the ray {inside.sum()}, crossed by its "
      f"surface {crossed.sum()}, of which acceptors {kept.sum()}; holes {holes.sum()} (in the block "
      f"{(holes & (zone != 0)).sum()}), neither inside nor crossed {(holes & ~inside & ~crossed).sum()}")
assert not np.any(inside & ~holes) and not np.any(holes & ~inside & ~crossed)
assert np.all(types[kept] == 1) and kept.sum() <= 0.2*crossed.sum()
# (earlier in the run some of them stayed acceptors)
keptPerStep = swimfoam.read_series(".", "swimOverset", "stencil.dat")["surfaceAcceptors"].astype(int)
print(f"surface cells kept as acceptors per step: {keptPerStep.tolist()}")
assert keptPerStep.max() > 0
acc = np.flatnonzero(types == 1)
st = stencilio.read_stencils(".", end)
assert set(st) == set(acc.tolist()), (len(st), acc.size)
assert all(len(d) > 0 for d in st.values())
index = {a: i for i, a in enumerate(st)}
M = np.zeros((len(st), len(st)))
for a, s in st.items():
    for c, w in s:
        if c in index:
            M[index[a], index[c]] += abs(w)
x = np.ones(len(st))
for _ in range(200):
    y = M @ x
    gain = np.linalg.norm(y)/np.linalg.norm(x)
    if not gain > 0:
        break  # no chain of acceptor donors returns: the radius is 0
    x = y/np.linalg.norm(y)
# A stencil's face neighbours are solved cells: an acceptor among its donors
# is only its donor cell (an explicit interpolation, of nut, reads an
# acceptor's value from before the interpolation)
nAcceptorDonors = max(sum(1 for c, w in s if c in index) for s in st.values())
print(f"acceptors {acc.size}, each with donors ({min(len(d) for d in st.values())}-{max(len(d) for d in st.values())}), "
      f"{int((M.sum(axis=1) > 0).sum())} with acceptor donors, at most {nAcceptorDonors} in one stencil; "
      f"gain of the acceptor-to-acceptor weights {gain:.3g}")
assert gain < 0.5 and nAcceptorDonors <= 1
PY
pass "ray's default block: holes inside the ray or on its surface, no acceptor loops"

cd "$WORK/cownoseRayParallel"
runDecomposed "$solver"
# body.dat: F, speed, position. v1912 overset picks
# donors per processor: forces differ ~5e-4; measured: force 5.5e-4, speed
# 4.9e-4, position 2.6e-3 (of its largest value; the position after the
# first steps carries the early difference)
compareWithSerial "$WORK/cownoseRay/postProcessing/swimmerMotion/0/body.dat" \
    postProcessing/swimmerMotion/0/body.dat F:2e-3 speed:2e-3 position:5e-3
"$SWIMFOAM_PYTHON" - "$WORK/cownoseRay" "$end" <<'PY' || fail "decomposed stencil differs from serial"
import sys, stencilio
nAcc, differ, dw = stencilio.compare(stencilio.read_stencils(sys.argv[1], sys.argv[2]),
                                     stencilio.read_stencils(".", sys.argv[2]))
print(f"2 ranks: {nAcc} acceptors, {len(differ)} with other donors, max weight difference {dw:.1e}")
# The body is free: its decomposed position differs (1e-4 of the travel,
# 4e-8 m, from the flow solve's decomposition difference), so the weights
# move with it (measured 2.9e-6); the donors must not
assert not differ and dw < 1e-4
PY
pass "2 ranks: body history matches serial, the same overset donors"
