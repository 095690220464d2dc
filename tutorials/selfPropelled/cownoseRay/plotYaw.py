#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Plot the yaw moment and yaw rate of planar ray runs: yaw.png, and summarise.

For runs made with `./Allrun -planar` (forward gait) or `./Allrun -turn`
(the left fin's wave reversed), the body free in surge, sway and yaw
(sixDoF): reads each case's solver log (log.overPimpleDyMFoam: the sixDoF
body's report, centre of mass, orientation and angular velocity per step)
and its yawMoment forces function object (postProcessing/yawMoment/*/:
force and moment about a fixed point), and plots against t/T the yaw moment
about the moving centre of mass, M_c = M_p - (c - p) x F, and the yaw rate.
Prints per case the mean yaw moment over the first beat [0, T] and over
[T/2, 3T/2] (after the half-beat ramp), the yaw rate and angle, the centre
of mass and the surge speed at the end.

The gait is read from constant/dynamicMeshDict (the fins' waveDirection).

Usage:
    plotYaw.py --case DIR [--case DIR ...] [--output yaw.png]
"""

import argparse
import glob
import os
import re
import subprocess

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def entry(case, key):
    """A value of constant/dynamicMeshDict (foamDictionary), None if absent."""
    out = subprocess.run(
        ["foamDictionary", "-entry", key, "-value",
         os.path.join(case, "constant", "dynamicMeshDict")],
        capture_output=True, text=True)
    return out.stdout.strip() if out.returncode == 0 else None


def body_history(case):
    """Per step: t, centre of mass (3), angular velocity (3), yaw [rad]."""
    log = os.path.join(case, "log.overPimpleDyMFoam")
    if not os.path.isfile(log):
        raise SystemExit(f"plotYaw.py: no {log}")
    text = open(log).read()
    num = r"(\S+)"
    rows = []
    for t, block in re.findall(r"\nTime = (\S+)\n(.*?)(?=\nTime = |\Z)", text, re.S):
        c = re.findall(r"Centre of mass: \(" + " ".join([num]*3) + r"\)", block)
        w = re.findall(r"Angular velocity: \(" + " ".join([num]*3) + r"\)", block)
        q = re.findall(r"Orientation: \(" + " ".join([num]*9) + r"\)", block)
        if c and w and q:
            Q = [float(x) for x in q[-1]]
            rows.append([float(t)] + [float(x) for x in c[-1]]
                        + [float(x) for x in w[-1]]
                        + [np.arctan2(Q[3], Q[0])])
    if not rows:
        raise SystemExit(f"plotYaw.py: {log} has no sixDoF report (body 'report true')")
    return np.array(rows)


def forces_file(case, name):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "yawMoment",
                                          "*", name)))
    if not files:
        raise SystemExit(f"plotYaw.py: no postProcessing/yawMoment/*/{name} in {case}")
    cofr = None
    rows = []
    for path in files:
        for line in open(path):
            if line.startswith("# CofR"):
                cofr = np.array([float(x) for x in
                                 line.split("(")[1].split(")")[0].split()])
            if line.startswith("#") or not line.strip():
                continue
            v = line.replace("(", " ").replace(")", " ").split()
            rows.append([float(x) for x in v[:4]])
    return np.array(rows), cofr


def analyse(case):
    f = float(entry(case, "swimmerMotionCoeffs/kinematics/frequency"))
    left = entry(case, "swimmerMotionCoeffs/kinematics/leftFin/waveDirection")
    right = entry(case, "swimmerMotionCoeffs/kinematics/rightFin/waveDirection")
    turn = (left or "1") != (right or "1")
    body = body_history(case)
    F, _ = forces_file(case, "force.dat")
    M, p = forces_file(case, "moment.dat")
    if p is None:
        p = np.zeros(3)
    t = M[:, 0]
    c = np.column_stack([np.interp(t, body[:, 0], body[:, 1 + k]) for k in range(3)])
    r = c - p
    Fi = np.column_stack([np.interp(t, F[:, 0], F[:, 1 + k]) for k in range(3)])
    Mz = M[:, 3] - (r[:, 0]*Fi[:, 1] - r[:, 1]*Fi[:, 0])
    return dict(name=os.path.basename(os.path.abspath(case)), f=f, turn=turn,
                t=t, Mz=Mz, body=body)


def mean_over(t, y, a, b):
    sel = (t >= a) & (t <= b)
    if sel.sum() < 2 or t[sel][-1] - t[sel][0] < 0.9*(b - a):
        return float("nan")
    return np.trapz(y[sel], t[sel])/(t[sel][-1] - t[sel][0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", action="append", required=True)
    parser.add_argument("--output", default="yaw.png")
    args = parser.parse_args()

    runs = [analyse(c) for c in args.case]
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for run in runs:
        T = 1/run["f"]
        label = f"{run['name']} ({'turn: left fin reversed' if run['turn'] else 'forward'})"
        axes[0].plot(run["t"]/T, run["Mz"], lw=0.9, label=label)
        b = run["body"]
        axes[1].plot(b[:, 0]/T, b[:, 6], lw=0.9, label=label)

        end = b[-1]
        speed = np.gradient(b[:, 1], b[:, 0])
        print(f"{run['name']}: {'turn' if run['turn'] else 'forward'} gait, "
              f"{len(b)} steps to t = {end[0]:.4g} s")
        print(f"    mean yaw moment about the centre of mass: beat [0, T] "
              f"{mean_over(run['t'], run['Mz'], 0, T):.4g} N m, "
              f"[T/2, 3T/2] {mean_over(run['t'], run['Mz'], 0.5*T, 1.5*T):.4g} N m; "
              f"largest |M_z| {np.abs(run['Mz']).max():.4g} N m")
        print(f"    at the end: yaw rate {end[6]:.4g} rad/s "
              f"({np.degrees(end[6]):.4g} deg/s), yaw {np.degrees(end[7]):.4g} deg, "
              f"centre of mass ({end[1]:.4g}, {end[2]:.4g}) m, "
              f"dx/dt {speed[-1]:.4g} m/s")
    axes[0].set_ylabel("yaw moment about the CoM [N m]")
    axes[0].axhline(0, color="k", lw=0.5)
    axes[0].legend(fontsize=8)
    axes[1].set_ylabel("yaw rate [rad/s]")
    axes[1].axhline(0, color="k", lw=0.5)
    axes[1].set_xlabel("t/T")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle("cownose ray, 3D, free in surge, sway and yaw (z up, "
                 "positive: turning left)", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
