"""Read swimOverset's stencil files (writeStencil true) in the undecomposed
mesh's cell numbering, to compare stencils across decompositions."""
import glob
import os

import numpy as np
from swimfoam.fields import read_boundary, read_label_list, read_face_list as read_faces
from swimfoam.fields import read_scalar_list as read_scalar_field


def read_stencils(case, time):
    """{acceptor: sorted [(donor, weight), ...]} in undecomposed numbering
    for the stencil written at `time` by a serial or decomposed run."""
    d = os.path.join(case, "postProcessing", "swimOverset", time)
    files = sorted(glob.glob(os.path.join(d, "*")))
    assert files, f"no stencil files in {d}"
    addressing = {}
    for f in files:
        name = os.path.basename(f)
        if name.startswith("processor"):
            proc = int(name[len("processor"):])
            addressing[proc] = read_label_list(
                os.path.join(case, f"processor{proc}", "constant", "polyMesh",
                             "cellProcAddressing"))

    def to_global(proc, cell):
        return int(addressing[proc][cell]) if addressing else cell

    stencils = {}
    for f in files:
        name = os.path.basename(f)
        own = int(name[len("processor"):]) if name.startswith("processor") else None
        for line in open(f):
            if line.startswith("#"):
                continue
            v = line.split()
            acceptor = to_global(own, int(v[0])) if own is not None else int(v[0])
            n = int(v[1])
            donors = []
            for i in range(n):
                proc, cell, w = int(v[2 + 3*i]), int(v[3 + 3*i]), float(v[4 + 3*i])
                donors.append((to_global(proc, cell) if addressing else cell, w))
            assert acceptor not in stencils, f"acceptor {acceptor} twice"
            stencils[acceptor] = sorted(donors)
    return stencils


def compare(a, b):
    """(number of acceptors, acceptors whose donor sets differ, max weight
    difference over the common ones)"""
    differ = sorted(set(a) ^ set(b))
    dw = 0.0
    for k in set(a) & set(b):
        da, db = a[k], b[k]
        if [d for d, _ in da] != [d for d, _ in db]:
            differ.append(k)
            continue
        dw = max(dw, max(abs(x - y) for (_, x), (_, y) in zip(da, db)))
    return len(a), differ, dw


def patch_range(path, name):
    """(startFace, nFaces) of a patch in polyMesh/boundary."""
    patch = read_boundary(path)[name]
    return int(patch["startFace"]), int(patch["nFaces"])


def inside_outline(C, X, faces, face_ids):
    """Which points C lie inside the closed outline that the back-plane edges
    of the given wall faces of a 2D mesh (X its points) form: the crossing
    number of a ray in +x (an implementation independent of swimOverset's)."""
    zmin = X[:, 2].min()
    edges = []
    for i in face_ids:
        back = [p for p in faces[i] if abs(X[p, 2] - zmin) < 1e-9]
        assert len(back) == 2, f"face {i} has {len(back)} points on the back plane"
        edges.append(back)
    e = np.array(edges)
    a, b = X[e[:, 0], :2], X[e[:, 1], :2]
    x, y = C[:, 0:1], C[:, 1:2]
    cond = (a[:, 1] > y) != (b[:, 1] > y)
    xc = a[:, 0] + (y - a[:, 1])*(b[:, 0] - a[:, 0])/np.where(cond, b[:, 1] - a[:, 1], 1)
    return np.sum(cond & (xc > x), axis=1) % 2 == 1


def face_centre(P):
    """The centre of the face with points P as OpenFOAM defines it: the
    centroids of the triangles fanned round the point average, weighted by
    their areas (the point average of a planar parallelogram)."""
    c = P.mean(axis=0)
    if len(P) == 3:
        return c
    Q = np.roll(P, -1, axis=0)
    a = np.linalg.norm(np.cross(Q - P, c - P), axis=1)
    return ((P + Q + c)*a[:, None]).sum(axis=0)/(3*a.sum()) if a.sum() > 0 else c


def surface_sample_cells(X, faces, owner, neighbour, face_ids, cells, tol=1e-9):
    """Which of the given cells (a boolean mask over all cells) contain a
    sample of the given wall faces (their points, edge midpoints and
    centres), each cell taken as its axis-aligned bounding box (exact for a
    blockMesh box's cells; a sample on a face is in the cells on both
    sides)."""
    samples = []
    for i in face_ids:
        f = faces[i]
        P = X[f]
        samples.extend(P)
        samples.extend(0.5*(P + np.roll(P, -1, axis=0)))
        samples.append(face_centre(P))
    S = np.array(samples)
    n = len(cells)
    lo = np.full((n, 3), np.inf)
    hi = np.full((n, 3), -np.inf)
    for i, f in enumerate(faces):
        P = X[f]
        for c in (owner[i], neighbour[i] if i < len(neighbour) else -1):
            if c >= 0 and cells[c]:
                lo[c] = np.minimum(lo[c], P.min(axis=0))
                hi[c] = np.maximum(hi[c], P.max(axis=0))
    found = np.zeros(n, bool)
    for c in np.flatnonzero(cells):
        eps = tol*np.linalg.norm(hi[c] - lo[c])
        found[c] = np.any(np.all((S >= lo[c] - eps) & (S <= hi[c] + eps), axis=1))
    return found
