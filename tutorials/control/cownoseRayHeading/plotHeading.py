#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""The commanded and achieved heading of control/cownoseRayHeading's ray,
the turning bias the controller set, and the input power against the same
ray swimming straight: heading.png, and per stretch of constant commanded
yaw the settling time (the period-mean yaw within +-band degrees of the
command from then on), the overshoot (of the period mean and of the yaw
itself), the steady error and ripple over the last `tail` seconds; the input
energy of the turn, E = int P_in dt from the step of the command to the
settling time and to the end (the last time both runs reached), against
the straight ray's over the same time.

    plotHeading.py [--turn turn] [--straight straight] [-o heading.png]
                   [--band 1] [--tail 1]

The yaw is the body's rotation about z (body.dat's rotation matrix), the
period mean its mean over the last period 1/f of the gait.
"""

import argparse
import math

import numpy as np
import swimfoam


def history(case):
    """time, yaw [deg], speed [m/s] and the centre of mass's travel (x, y)
    from body.dat; time and P_in from swimPerf."""
    body = swimfoam.body_history(case)
    yaw = np.degrees(np.unwrap(np.arctan2(body["rotation_yx"], body["rotation_xx"])))
    perf = swimfoam.read_series(case, "swimPerf", "swimmingPerformance.dat")
    return dict(t=body["time"], yaw=yaw, speed=body["speed"],
                xy=body.array("translation_x", "translation_y")[:, :2],
                tP=perf["time"], P=perf["Pin"])


def energy(run, t0, t1):
    """int P_in dt over [t0, t1] (trapezoids; nan past the run's end)."""
    if not (np.isfinite(t1) and t1 <= run["tP"][-1] + 1e-9):
        return float("nan")
    return swimfoam.mean_over(run["tP"], run["P"], t0, t1)*(t1 - t0)


def analyse(turn, straight, band, tail):
    dmd = turn + "/constant/dynamicMeshDict"
    f = swimfoam.scalar(dmd, "swimmerMotionCoeffs/kinematics/frequency")
    control = swimfoam.read_series(turn, "swimmerMotion", "control.dat")
    runs = {"turn": history(turn), "straight": history(straight)}
    for run in runs.values():
        run["mean"] = swimfoam.trailing_means(run["t"], run["yaw"], 1/f)
    t = control["time"]
    reference = control["targetYaw"]
    T = runs["turn"]
    mean = np.interp(t, T["t"], T["mean"], left=np.nan)
    rows = []
    for a, b in swimfoam.command_segments(reference):
        t0, t1, command = t[a], t[b - 1], reference[b - 1]
        before = mean[a] if np.isfinite(mean[a]) else 0.0
        r = swimfoam.step_response(t[a:b], mean[a:b], command, before, band, tail)
        yaw = np.interp(t[a:b], T["t"], T["yaw"])
        row = dict(start=t0, end=t1, command=command, **r,
                   overshootYaw=swimfoam.overshoot(yaw, command, before),
                   bias=np.mean(control["bias"][(t >= t1 - tail) & (t <= t1)]))
        if a > 0:
            common = min(t1, *(run["tP"][-1] for run in runs.values()))
            for name, t_end in (("settled", t0 + r["settling"]), ("end", common)):
                row["E_" + name] = {k: energy(v, t0, t_end) for k, v in runs.items()}
                row["t_" + name] = t_end
        rows.append(row)
    return dict(f=f, control=control, runs=runs, rows=rows)


def plot(result, output):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f, c, runs = result["f"], result["control"], result["runs"]
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 7.5))
    T, S = runs["turn"], runs["straight"]
    ax[0].plot(T["t"], T["yaw"], lw=0.5, color="0.6", label="turn: yaw")
    ax[0].plot(T["t"], T["mean"], lw=1.5, label="turn: period mean")
    ax[0].plot(S["t"], S["mean"], lw=1.0, label="straight: period mean")
    ax[0].plot(c["time"], c["targetYaw"], "k--", lw=1, label="commanded")
    ax[0].set_ylabel("yaw [deg] (about +z)")
    ax[0].legend(loc="lower right", fontsize=8)
    ax[1].plot(c["time"], c["bias"], lw=0.8)
    ax[1].set_ylabel("bias b (fins 1 ± b)")
    for name, run in runs.items():
        ax[2].plot(run["tP"], swimfoam.trailing_means(run["tP"], run["P"], 1/f),
                   lw=1.2, label=name)
    ax[2].set_ylabel("period-mean P_in [W]")
    ax[2].set_xlabel("t [s]")
    ax[2].legend(loc="lower right", fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("cownoseRayHeading: headingPI on the fins' amplitude bias", fontsize=10)
    fig.tight_layout()
    fig.savefig(output, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--turn", default="turn")
    parser.add_argument("--straight", default="straight")
    parser.add_argument("-o", "--output", default="heading.png")
    swimfoam.response.add_arguments(parser, 1.0, "settling band [deg] round the commanded yaw", 1.0)
    args = parser.parse_args()

    result = analyse(args.turn, args.straight, args.band, args.tail)
    for name, run in result["runs"].items():
        print("%s: to t = %.4g s, yaw %.3f deg, speed %.4f m/s, centre of mass moved "
              "(%.4f, %.4f) m" % (name, run["t"][-1], run["yaw"][-1], run["speed"][-1],
                                  *run["xy"][-1]))
    print("segment [s]   psi* [deg]  settling [s]  overshoot: period mean, yaw [deg]"
          "  steady error [deg]  ripple [deg]  bias")
    for r in result["rows"]:
        print("%5.2f-%-5.2f %9.2f  %12s  %13.3f, %8.3f  %18.3f  %12.3f  %.4f"
              % (r["start"], r["end"], r["command"],
                 "%.2f" % r["settling"] if math.isfinite(r["settling"]) else "not settled",
                 r["overshoot"], r["overshootYaw"], r["error"], r["ripple"], r["bias"]))
        for name in ("settled", "end"):
            if "E_" + name in r and math.isfinite(r["t_" + name]):
                E = r["E_" + name]
                print("    input energy %.2f-%.2f s (%s): turn %.4g J, straight %.4g J, "
                      "ratio %.4f" % (r["start"], r["t_" + name], name, E["turn"],
                                      E["straight"], E["turn"]/E["straight"]
                                      if math.isfinite(E["straight"]) else float("nan")))
    plot(result, args.output)
    print("wrote", args.output)


if __name__ == "__main__":
    swimfoam.run_main(main)
