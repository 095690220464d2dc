#!/usr/bin/env python3
"""
swimFoam tutorial cownoseRayFin: the fin-plus-body surface (STL).

A cownose-ray planform in the body frame (xi head to tail, eta lateral,
zeta vertical; origin at the leading edge of the fin root):
  - a rigid central body |eta| <= rootOffset from the snout to the tail,
  - on each side a triangular pectoral fin: root chord chordLength along
    the root line |eta| = rootOffset, a swept-back leading edge, a rounded
    tip at span Ls from the root;
  - symmetric NACA 00xx thickness: 20 % at the body centre, 15 % at fin
    mid-span, 12 % at the tip (linear in between), closed trailing edge.
Writes a closed, consistently (outward) oriented triangulated surface and
prints the undeformed positions of the monitor points of the dictionary.

Usage: makeFin.py [output.stl]   (default constant/triSurface/cownoseRayFin.stl)
"""

import os
import sys
from collections import Counter

import numpy as np

# Planform [m] (the book's reference fin, doc/kinematics.md, cownoseRay)
chordLength = 0.5   # Lc, fin base (root chord)
span = 0.35         # Ls, root to tip
rootOffset = 0.06   # half-width of the rigid central body
tipXi = 0.45        # chordwise position of the fin tip (swept back)
tipRounding = 0.15  # chord ~ sqrt(distance to the tip) within about this fraction
snoutXi = -0.04     # body from the snout ...
tailXi = 0.54       # ... to the tail: body length 0.58
thicknessRoot, thicknessMid, thicknessTip = 0.20, 0.15, 0.12

# Resolution
nChord = 40         # chordwise intervals (cosine spacing)
nSpan = 32          # spanwise intervals per fin (clustered at the tip)
nBody = 4           # spanwise intervals across the body


def fin_edges(u):
    """Leading and trailing edge xi at fractional span u in [0, 1]"""
    chord = chordLength*np.sqrt((1 - u)*(1 - u + tipRounding)/(1 + tipRounding))
    mid = 0.5*chordLength + u*(tipXi - 0.5*chordLength)
    return mid - 0.5*chord, mid + 0.5*chord


def body_edges(q):
    """Leading and trailing edge xi at q = |eta|/rootOffset in [0, 1]:
    rounded snout and tail meeting the fin root chord"""
    return snoutXi*(1 - q**2), tailXi + (chordLength - tailXi)*q**2


def edges(eta):
    e = abs(eta)
    if e <= rootOffset:
        return body_edges(e/rootOffset)
    return fin_edges(min(1.0, (e - rootOffset)/span))


def thickness_ratio(eta):
    e = abs(eta)
    return np.interp(
        e, [0, rootOffset, rootOffset + 0.5*span, rootOffset + span],
        [thicknessRoot, thicknessRoot, thicknessMid, thicknessTip])


def naca_half_thickness(x, ratio):
    """NACA 4-digit half thickness per unit chord, closed trailing edge"""
    return 5*ratio*(0.2969*np.sqrt(x) - 0.1260*x - 0.3516*x**2
                    + 0.2843*x**3 - 0.1036*x**4)


def span_stations():
    """eta from the left tip to the right tip; the fin root lines included"""
    fin = rootOffset + span*np.sin(0.5*np.pi*np.arange(1, nSpan + 1)/nSpan)
    body = np.linspace(-rootOffset, rootOffset, nBody + 1)
    return np.concatenate([-fin[::-1], body, fin])


def surface():
    """Points and outward triangles of the closed fin-plus-body surface"""
    x = 0.5*(1 - np.cos(np.pi*np.arange(nChord + 1)/nChord))
    points = []
    upper, lower = [], []    # per station, vertex index per chordwise point

    for eta in span_stations():
        le, te = edges(eta)
        chord = te - le
        if chord <= 0:       # a tip: a single vertex
            points.append((le, eta, 0.0))
            tip = [len(points) - 1]*(nChord + 1)
            upper.append(tip)
            lower.append(tip)
            continue
        z = chord*naca_half_thickness(x, thickness_ratio(eta))
        up, lo = [], []
        for i in range(nChord + 1):
            xi = le + chord*x[i]
            if i in (0, nChord):      # leading and trailing edge: shared
                points.append((xi, eta, 0.0))
                up.append(len(points) - 1)
                lo.append(len(points) - 1)
            else:
                points.append((xi, eta, z[i]))
                up.append(len(points) - 1)
                points.append((xi, eta, -z[i]))
                lo.append(len(points) - 1)
        upper.append(up)
        lower.append(lo)

    triangles = []
    for j in range(len(upper) - 1):
        for i in range(nChord):
            # xi grows with i, eta with j: (a, b, c) turns about +zeta
            a, b, c, d = upper[j][i], upper[j][i + 1], upper[j + 1][i + 1], upper[j + 1][i]
            triangles += [(a, b, c), (a, c, d)]
            a, b, c, d = lower[j][i], lower[j][i + 1], lower[j + 1][i + 1], lower[j + 1][i]
            triangles += [(a, c, b), (a, d, c)]
    triangles = [t for t in triangles if len(set(t)) == 3]
    return np.array(points), np.array(triangles)


def check_closed(triangles):
    """Every edge is used once in each direction: closed and oriented"""
    directed = Counter()
    for a, b, c in triangles:
        directed.update([(a, b), (b, c), (c, a)])
    bad = [e for e, n in directed.items() if n != 1 or directed[(e[1], e[0])] != 1]
    if bad:
        sys.exit("makeFin.py: surface not closed/oriented at edges %s" % bad[:5])


def check_outward(points, triangles):
    """Positive enclosed volume (divergence theorem): normals point outwards"""
    p = points[triangles]
    volume = np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum()/6
    if volume <= 0:
        sys.exit("makeFin.py: inward-oriented surface (volume %g)" % volume)
    return volume


def write_stl(path, points, triangles):
    p = points[triangles]
    normals = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "w") as f:
        f.write("solid cownoseRayFin\n")
        for n, tri in zip(normals, p):
            f.write(" facet normal %.9g %.9g %.9g\n  outer loop\n" % tuple(n))
            for v in tri:
                f.write("   vertex %.9g %.9g %.9g\n" % tuple(v))
            f.write("  endloop\n endfacet\n")
        f.write("endsolid cownoseRayFin\n")


def monitor_points():
    """Mid leading edge, tip and mid trailing edge of the right fin"""
    etaMid = rootOffset + 0.5*span
    le, te = fin_edges(0.5)
    return {
        "midLeadingEdge": (le, etaMid, 0.0),
        "finTip": (tipXi, rootOffset + span, 0.0),
        "midTrailingEdge": (te, etaMid, 0.0),
    }


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "constant/triSurface/cownoseRayFin.stl"
    points, triangles = surface()
    check_closed(triangles)
    volume = check_outward(points, triangles)
    write_stl(path, points, triangles)

    print("Wrote %s: %d points, %d triangles, closed, volume %.4g m^3"
          % (path, len(points), len(triangles), volume))
    print("Planform: span %.3f m (tip to tip), body length %.3f m, fin root chord %.3f m"
          % (2*(rootOffset + span), tailXi - snoutXi, chordLength))
    print("Monitor points (undeformed, for constant/dynamicMeshDict):")
    for name, p in monitor_points().items():
        print("    %-16s (%.4f %.4f %.4f);" % ((name,) + p))


if __name__ == "__main__":
    main()
