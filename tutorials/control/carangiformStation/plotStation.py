#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""The commanded and achieved gap of control/carangiformStation's follower
to its leader, the frequency the controller set and both swimmers' input
power: station.png, and per stretch of constant commanded gap the settling
time (the period-mean gap within +-band of the command from then on), the
overshoot, the steady error, and the follower's and the leader's frequency,
speed and input power (means over the stretch's last `tail` seconds).

    plotStation.py [case] [-o station.png] [--band 0.05] [--tail 5]

The gap is the controller's, g = (x_leader - x_follower).e: x a swimmer's
kinematics origin (its snout at t = 0) carried by its body's translation
(body.dat), e the follower's swimming direction; the period-mean gap is
the mean over the last period 1/f of the follower's gait.
"""

import argparse
import os

import numpy as np
import swimfoam

SWIMMERS = ("leader", "follower")


def snouts(case, dmd):
    """Per swimmer: (time, the snout's position now) from body.dat and the
    kinematics origin."""
    out = {}
    for s in SWIMMERS:
        origin = np.array(swimfoam.vector(
            dmd, f"swimmerMotionCoeffs/swimmers/{s}/kinematics/origin"))
        body = swimfoam.body_history(case, s)
        moved = body.array("translation_x", "translation_y", "translation_z")
        out[s] = (body["time"], origin + moved)
    return out


def analyse(case, band, tail):
    dmd = os.path.join(case, "constant", "dynamicMeshDict")
    # the follower swims head first along -longitudinal (its body's default)
    e = -np.array(swimfoam.vector(
        dmd, "swimmerMotionCoeffs/swimmers/follower/kinematics/longitudinal"))
    f0 = {s: swimfoam.scalar(dmd, f"swimmerMotionCoeffs/swimmers/{s}/kinematics/frequency")
          for s in SWIMMERS}
    control = swimfoam.read_series(case, "swimmerMotion/follower", "control.dat")
    t = control["time"]
    x = snouts(case, dmd)
    at = {s: np.column_stack([np.interp(t, x[s][0], x[s][1][:, k]) for k in range(3)])
          for s in SWIMMERS}
    gap = (at["leader"] - at["follower"]) @ e
    f = control["frequency"]
    mean = swimfoam.trailing_means(t, gap, 1/f)
    perf = {s: swimfoam.read_series(case, "swimPerf" + s.capitalize(),
                                    "swimmingPerformance.dat") for s in SWIMMERS}
    speed = {s: swimfoam.body_history(case, s) for s in SWIMMERS}

    rows = []
    reference = control["targetGap"]
    for a, b in swimfoam.command_segments(reference):
        t0, t1, command = t[a], t[b - 1], reference[b - 1]
        before = mean[a] if np.isfinite(mean[a]) else gap[a]
        r = swimfoam.step_response(t[a:b], mean[a:b], command, before, band, tail)
        row = dict(start=t0, end=t1, command=command, **r,
                   frequency=np.mean(f[(t >= t1 - tail) & (t <= t1)]))
        for s in SWIMMERS:
            p = perf[s]
            row["power_" + s] = swimfoam.mean_over(p["time"], p["Pin"], t1 - tail, t1)
            v = speed[s]
            row["speed_" + s] = swimfoam.mean_over(v["time"], v["speed"], t1 - tail, t1)
        rows.append(row)
    return dict(t=t, gap=gap, mean=mean, reference=reference, f=f, f0=f0,
                perf=perf, rows=rows)


def plot(run, output):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = run["t"]
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 7.5))
    ax[0].plot(t, run["gap"], lw=0.5, color="0.6", label="gap")
    ax[0].plot(t, run["mean"], lw=1.5, label="period mean")
    ax[0].plot(t, run["reference"], "k--", lw=1, label="commanded")
    ax[0].set_ylabel("gap g [m] (snout to snout)")
    ax[0].legend(loc="lower right", fontsize=8)
    ax[1].plot(t, run["f"], lw=0.8, label="follower (stationKeeping)")
    ax[1].axhline(run["f0"]["leader"], color="k", lw=0.8, ls=":", label="leader (fixed)")
    ax[1].set_ylabel("f [Hz]")
    ax[1].legend(loc="upper right", fontsize=8)
    for s in SWIMMERS:
        p = run["perf"][s]
        fs = run["f0"]["leader"] if s == "leader" else np.interp(p["time"], t, run["f"])
        ax[2].plot(p["time"], swimfoam.trailing_means(p["time"], p["Pin"], 1/fs),
                   lw=1.2, label=s)
    ax[2].set_ylabel("period-mean P_in [W] (rho = 1)")
    ax[2].set_xlabel("t [s]")
    ax[2].legend(loc="upper right", fontsize=8)
    fig.suptitle("carangiformStation: stationKeeping on the follower's frequency")
    fig.tight_layout()
    fig.savefig(output, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("case", nargs="?", default="pair")
    parser.add_argument("-o", "--output", default="station.png")
    swimfoam.response.add_arguments(parser, 0.05, "settling band [m] round the commanded gap", 5)
    args = parser.parse_args()

    run = analyse(args.case, args.band, args.tail)
    print("segment [s]   g* [m]  settling [s]  overshoot [m]  steady error [m]"
          "  f_F [Hz]  U_F, U_L [m/s]  P_in F, L [W]")
    for r in run["rows"]:
        print("%5.1f-%-5.1f %6.3f  %12.2f  %13.4f  %16.4f  %8.3f  %.4f, %.4f  %.3e, %.3e"
              % (r["start"], r["end"], r["command"], r["settling"], r["overshoot"],
                 r["error"], r["frequency"], r["speed_follower"], r["speed_leader"],
                 r["power_follower"], r["power_leader"]))
    plot(run, args.output)
    print("wrote", args.output)


if __name__ == "__main__":
    swimfoam.run_main(main)
