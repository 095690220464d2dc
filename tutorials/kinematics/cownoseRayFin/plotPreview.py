#!/usr/bin/env python3
"""
swimFoam tutorial cownoseRayFin: pictures of the kinematics preview.

Reads the output of swimKinematicsPreview (postProcessing/kinematicsPreview:
the VTK surface series and monitorPoints.csv) and writes
  - finPhases.png: the deformed fin at four phases of the period, in
    perspective, and a front view (eta-zeta) of the section xi = const
    through the fins at the same phases;
  - monitorPoints.png: the vertical (zeta) motion over the period of the
    mid leading edge, the fin tip and the mid trailing edge, with the closed
    form of the arc model (doc/kinematics.md, cownoseRay) evaluated independently
    from the dictionary's parameters.

Usage: plotPreview.py [caseDir]
"""

import base64
import json
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection

import swimfoam  # swimFoam's utilities/python (etc/bashrc)

phases = (0, 0.25, 0.5, 0.75)       # t/T of the pictures
sectionXi = 0.25                    # front-view section [m]
monitorOrder = ("midLeadingEdge", "finTip", "midTrailingEdge")


# ---- Reading -----------------------------------------------------------------

def data_array(element):
    """Values of a VTK XML DataArray, ascii or inline base64 (UInt64 header)"""
    text = element.text.strip()
    dtype = {"Float32": "<f4", "Float64": "<f8", "Int32": "<i4", "Int64": "<i8"}[element.get("type")]
    if element.get("format") == "ascii":
        values = np.array(text.split(), dtype=float).astype(dtype)
    else:
        values = np.frombuffer(base64.b64decode(text)[8:], dtype=dtype)
    n = int(element.get("NumberOfComponents", 1))
    return values.reshape(-1, n) if n > 1 else values


def read_vtp(path):
    """Points, triangles (fan-split polygons) and point arrays of a .vtp"""
    arrays = {da.get("Name"): data_array(da) for da in ET.parse(path).getroot().iter("DataArray")}
    connectivity, offsets = arrays["connectivity"], arrays["offsets"]
    triangles = []
    start = 0
    for end in offsets:
        poly = connectivity[start:end]
        triangles += [(poly[0], poly[k], poly[k + 1]) for k in range(1, len(poly) - 1)]
        start = end
    return arrays["Points"].astype(float), np.array(triangles), arrays


def read_series(directory):
    with open(os.path.join(directory, "surface.vtp.series")) as f:
        files = json.load(f)["files"]
    return [(e["time"], os.path.join(directory, e["name"])) for e in files]


def read_monitors(path):
    """name -> (t, zeta) arrays"""
    table = swimfoam.read_csv(path)
    return {name: np.array([[t, z] for t, z, n in
                            zip(table["time"], table["z"], table["point"])
                            if n == name]).T
            for name in dict.fromkeys(table["point"])}


def read_kinematics(path):
    """The scalar entries and monitor points of the kinematics dictionary"""
    kinematics = swimfoam.Dictionary(path, "swimmerMotionCoeffs/kinematics")
    params = {key: kinematics.scalar(key) for key in
              ("frequency", "chordLength", "span", "chordWaves", "thetaMax", "rootOffset")}
    params["monitors"] = {name: np.array(kinematics.vector("monitorPoints/" + name))
                          for name in monitorOrder}
    return params


# ---- Closed form (doc/kinematics.md, cownoseRay) -----------------------------

def arc_zeta(X, t, p):
    """Vertical position of a mid-surface fin point X = (xi, eta, 0)"""
    phi = 2*np.pi*p["chordWaves"]/p["chordLength"]
    kappa = np.radians(p["thetaMax"])*np.sin(phi*X[0] - 2*np.pi*p["frequency"]*t)/p["span"]
    s = abs(X[1]) - p["rootOffset"]
    small = np.abs(kappa*s) < 1e-6
    safe = np.where(small, 1, kappa)
    return np.where(small, 0.5*kappa*s**2, (1 - np.cos(kappa*s))/safe)


# ---- Pictures ----------------------------------------------------------------

def section(points, triangles, xi):
    """Segments (eta, zeta) of the surface cut by the plane xi = const"""
    segments = []
    f = points[:, 0] - xi
    for tri in triangles:
        crossing = []
        for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            if (f[a] < 0) != (f[b] < 0):
                w = f[a]/(f[a] - f[b])
                crossing.append((1 - w)*points[a, 1:] + w*points[b, 1:])
        if len(crossing) == 2:
            segments.append(crossing)
    return segments


def nearest_samples(series):
    t0, t1 = series[0][0], series[-1][0]
    times = np.array([t for t, _ in series])
    return [int(np.argmin(np.abs(times - (t0 + phase*(t1 - t0))))) for phase in phases]


def plot_phases(series, period, out):
    fig = plt.figure(figsize=(12, 12))
    grid = fig.add_gridspec(3, 2, height_ratios=(1, 1, 0.9), hspace=0.05, wspace=0.0)
    colours = plt.cm.viridis(np.linspace(0, 0.85, len(phases)))
    front = fig.add_subplot(grid[2, :])

    zMax = 0.0
    samples = [(series[k][0], read_vtp(series[k][1])) for k in nearest_samples(series)]
    for _, (points, _, _) in samples:
        zMax = max(zMax, np.abs(points[:, 2]).max())

    for n, (t, (points, triangles, _)) in enumerate(samples):
        ax = fig.add_subplot(grid[n//2, n % 2], projection="3d")
        ax.plot_trisurf(points[:, 0], points[:, 1], points[:, 2], triangles=triangles,
                        cmap="coolwarm", vmin=-zMax, vmax=zMax, linewidth=0,
                        antialiased=False, shade=True)
        ax.view_init(elev=20, azim=-155)
        ax.set_box_aspect((np.ptp(points[:, 0]), np.ptp(points[:, 1]), 2*zMax), zoom=1.25)
        ax.set_zlim(-zMax, zMax)
        ax.set_title("t/T = %.2f" % (t/period), y=0.95)
        ax.set_xlabel(r"$\xi$ [m]")
        ax.set_ylabel(r"$\eta$ [m]")
        ax.set_zticks([])
        ax.tick_params(labelsize=7)

        lines = LineCollection(section(points, triangles, sectionXi), colors=[colours[n]],
                               linewidths=1.6, label="t/T = %.2f" % (t/period))
        front.add_collection(lines)

    front.set_aspect("equal")
    front.autoscale()
    front.set_xlabel(r"$\eta$ [m]")
    front.set_ylabel(r"$\zeta$ [m]")
    front.set_title(r"Front view: section $\xi$ = %.2f m (fin thickness preserved along the bent arc)"
                    % sectionXi)
    front.legend(loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=9)
    front.grid(alpha=0.3)
    fig.suptitle("cownoseRay kinematics, reference fin: f = 1.04 Hz, Nc = 0.4, "
                 r"$\theta_{max}$ = 65$^\circ$ (swimKinematicsPreview)")
    fig.subplots_adjust(left=0.07, right=0.86, top=0.95, bottom=0.05)
    fig.savefig(out, dpi=110)
    plt.close(fig)


def plot_monitors(monitors, params, period, out):
    fig, ax = plt.subplots(figsize=(8, 4.8))
    labels = {"midLeadingEdge": "mid leading edge", "finTip": "fin tip",
              "midTrailingEdge": "mid trailing edge"}
    deviation = 0.0
    for name in monitorOrder:
        t, z = monitors[name]
        line, = ax.plot(t/period, z, label=labels[name], lw=1.8)
        tHalf = np.linspace(t[0], t[-1], 2*len(t) - 1)
        ax.plot(tHalf/period, arc_zeta(params["monitors"][name], tHalf, params), "o",
                mfc="none", ms=4, color=line.get_color())
        deviation = max(deviation, np.abs(z - arc_zeta(params["monitors"][name], t, params)).max())
    ax.plot([], [], "ko", mfc="none", ms=4, label="closed form (arc model)")
    ax.set_xlabel("t/T")
    ax.set_ylabel(r"$\zeta$ [m]")
    ax.set_title("Vertical motion of the right fin's monitor points")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return deviation


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    out = os.path.join(case, "postProcessing", "kinematicsPreview")
    params = read_kinematics(os.path.join(case, "constant", "dynamicMeshDict"))
    period = 1/params["frequency"]

    plot_phases(read_series(out), period, os.path.join(case, "finPhases.png"))
    deviation = plot_monitors(read_monitors(os.path.join(out, "monitorPoints.csv")),
                              params, period, os.path.join(case, "monitorPoints.png"))
    print("Wrote finPhases.png and monitorPoints.png")
    print("Largest |zeta - closed form| of the monitor points: %.3g m" % deviation)


if __name__ == "__main__":
    main()
