#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Speed of the free ribbon-fin robot against swimEstimate's start-up model.

Reads the body history postProcessing/swimmerMotion/*/body.dat (speed along
the swimming direction -x, > 0 forwards; restarted segments joined) and
swimEstimate's postProcessing/swimEstimate/surgeTransient.csv and
ribbonFinSummary.csv; prints the period means of the speed and the model's
speed at the same times, the model's steady speed and slip; plots both.
The body's force in body.dat is the fluid force on fin and hull (the
robot's bodyPatches); the split comes from the forces function objects,
postProcessing/forcesFin/*/force.dat and forcesHull/*/force.dat: per period
the fin's thrust and the hull's drag, and against them swimEstimate's
laws at the period's mean speed: the thrust law 1/2 Cx rho Ae (V-U)|V-U|
and the hull drag 1/2 rho CD Ap U|U| (the model's Cx, CD and Ap), with the
hull drag coefficient the CFD gives, D / (1/2 rho Ap <U>^2).

Usage:
    ribbonFinSpeed.py [--case DIR] [--plot speed.png]
"""

import argparse
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import swimfoam  # noqa: E402  (swimFoam's utilities/python, etc/bashrc)


def read_patch_force(case, name):
    """(time, force along -x) rows of the forces function object 'name'."""
    parts = swimfoam.segments(case, name, "force.dat")
    if not parts:
        return []
    forces = swimfoam.read_series(case, name, "force.dat")
    return list(zip(forces["Time"], -forces["total_x"]))


def period_mean(rows, t0, t1):
    """Mean of the (time, value) samples in (t0, t1]."""
    sel = [v for t, v in rows if t0 + 1e-9 < t <= t1 + 1e-9]
    return sum(sel)/len(sel) if sel else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", default=".")
    parser.add_argument("--plot", default="speed.png")
    args = parser.parse_args()
    settings = swimfoam.Dictionary(
        os.path.join(args.case, "constant", "caseSettings"))
    f = settings.scalar("frequency")
    try:
        rows = swimfoam.body_history(args.case).records()
    except FileNotFoundError as error:
        raise SystemExit("ribbonFinSpeed.py: %s" % error)
    if not rows:
        raise SystemExit("ribbonFinSpeed.py: no body history")
    est = os.path.join(args.case, "postProcessing", "swimEstimate")
    model = swimfoam.read_csv(os.path.join(est, "surgeTransient.csv"))
    summary = swimfoam.read_quantities(
        os.path.join(est, "ribbonFinSummary.csv"))
    tm = list(model["time"])
    um = list(model["speed"])

    def model_at(t):
        for k in range(1, len(tm)):
            if tm[k] >= t:
                w = (t - tm[k - 1])/(tm[k] - tm[k - 1])
                return um[k - 1] + w*(um[k] - um[k - 1])
        return um[-1]

    T = 1/f
    estimate = swimfoam.Dictionary(
        os.path.join(args.case, "system", "swimEstimateDict"), "ribbonFin")
    rho = estimate.scalar("rho")
    cx = estimate.scalar("Cx")
    cd = estimate.scalar("hullDragCoefficient")
    ap = estimate.scalar("hullFrontalArea")
    lf = estimate.scalar("finLength")
    hf = estimate.scalar("finHeight")
    theta = math.radians(estimate.scalar("thetaMax"))
    waves = settings.scalar("finWaves")
    ae = 2*lf*hf*math.sin(theta)
    V = f*lf/waves
    fin = read_patch_force(args.case, "forcesFin")
    hull = read_patch_force(args.case, "forcesHull")
    print("ribbonFinSpeed.py: %d steps, t = %g s, travelled %.4f m"
          % (len(rows), rows[-1]["time"], rows[-1]["position"]))
    print("  period  <U> CFD [m/s]  model U(end of period) [m/s]"
          "  <T fin> CFD [N]  model T(<U>) [N]  <D hull> CFD [N]"
          "  model D(<U>) [N]  CFD CD")
    k = 0
    speed = [(r["time"], r["speed"]) for r in rows]
    while (k + 1)*T <= rows[-1]["time"] + 1e-9:
        u = period_mean(speed, k*T, (k + 1)*T)
        tf = period_mean(fin, k*T, (k + 1)*T) if fin else float("nan")
        dh = -period_mean(hull, k*T, (k + 1)*T) if hull else float("nan")
        tmodel = 0.5*cx*rho*ae*(V - u)*abs(V - u)
        dmodel = 0.5*rho*cd*ap*u*abs(u)
        cdCfd = dh/(0.5*rho*ap*u*u) if u > 0 else float("nan")
        print("  %6d  %13.5f  %12.5f  %15.5f  %16.5f  %16.5f  %16.5f  %6.3f"
              % (k, u, model_at((k + 1)*T), tf, tmodel, dh, dmodel, cdCfd))
        k += 1
    last = rows[-1]
    if fin and hull:
        print("  t = %g s: U = %.5f m/s, a = %.5f m/s^2; fluid force on the"
              " robot %.5f N = fin %.5f N + hull %.5f N; m a / F = %.4f"
              % (last["time"], last["speed"], last["acceleration"], last["F"],
                 fin[-1][1], hull[-1][1],
                 swimfoam.scalar(
                     os.path.join(args.case, "constant", "dynamicMeshDict"),
                     "swimmerMotionCoeffs/body/mass")
                 * last["acceleration"]/last["F"]
                 if last["F"] else float("nan")))
    print("  model (Cx = its ribbonFin section's): steady speed %.4f m/s, slip"
          " U/V %.3f, St %.3f" % (summary["steadySpeed"],
                                  summary["steadySlip"],
                                  summary["steadyStrouhal"]))
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot([r["time"] for r in rows], [r["speed"] for r in rows], "k-",
            lw=0.8, label="CFD (fin and hull in the flow)")
    tend = rows[-1]["time"]
    ax.plot([t for t in tm if t <= 1.5*tend], [u for t, u in zip(tm, um)
                                                if t <= 1.5*tend],
            "C3--", label="swimEstimate surgeTransient")
    ax.axhline(summary["steadySpeed"], color="C3", lw=0.6, ls=":",
               label="model steady speed")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("U [m/s] (> 0 forwards)")
    ax.set_title("ribbonFin robot from rest, f = %g Hz" % f)
    ax.legend(fontsize="small")
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(args.case, args.plot), dpi=120)
    print("wrote %s" % args.plot)


if __name__ == "__main__":
    main()
