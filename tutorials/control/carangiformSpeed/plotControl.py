#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Commanded against achieved speed of control/carangiformSpeed, the
frequency the controller set and the input power: control.png, and per
segment of the commanded speed profile the settling time (the period-mean
speed within +-band of the command from then on), the overshoot, the steady
error, frequency and input power (means over the segment's last `tail`
seconds).

    plotControl.py [case] [-o control.png] [--band 0.02] [--tail 4]

The period-mean speed is the mean over the last period 1/f of the gait
(f as the controller set it).
"""

import argparse
import os

import numpy as np
import swimfoam


def analyse(case, band, tail):
    control = swimfoam.read_table(
        os.path.join(case, "postProcessing/swimmerMotion/0/control.dat"))
    perf = swimfoam.read_table(
        os.path.join(case, "postProcessing/swimPerf/0/swimmingPerformance.dat"))
    t = control["time"]
    reference = control["targetSpeed"]
    f = control["frequency"]
    mean = swimfoam.trailing_means(t, control["speed"], 1/f)

    rows = []
    for a, b in swimfoam.command_segments(reference):
        t0, t1, command = t[a], t[b - 1], reference[b - 1]
        before = mean[a] if np.isfinite(mean[a]) else 0.0
        r = swimfoam.step_response(t[a:b], mean[a:b], command, before,
                                   band*command, tail)
        last = (t >= t1 - tail) & (t <= t1)
        lastPerf = (perf["time"] >= t1 - tail) & (perf["time"] <= t1)
        rows.append(dict(
            start=t0, end=t1, command=command,
            settling=r["settling"],
            overshoot=r["overshoot"]/command,
            error=r["error"]/command,
            ripple=r["ripple"]/command,
            frequency=np.mean(f[last]),
            power=np.mean(perf["Pin"][lastPerf])))
    return control, perf, mean, rows


def plot(control, perf, mean, output):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = control["time"]
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
    ax[0].plot(t, control["speed"], lw=0.5, color="0.6", label="speed")
    ax[0].plot(t, mean, lw=1.5, label="period mean")
    ax[0].plot(t, control["targetSpeed"], "k--", lw=1, label="commanded")
    ax[0].set_ylabel("U [m/s]")
    ax[0].legend(loc="lower right", fontsize=8)
    ax[1].plot(t, control["frequency"], lw=0.8)
    ax[1].set_ylabel("f [Hz]")
    ax[2].plot(perf["time"], perf["Pin"], lw=0.3, color="0.6", label="P_in")
    ax[2].plot(perf["time"], swimfoam.trailing_means(
        perf["time"], perf["Pin"], 1/np.interp(perf["time"], t, control["frequency"])),
        lw=1.5, label="period mean")
    ax[2].set_ylabel("P_in [W] (rho = 1)")
    ax[2].set_xlabel("t [s]")
    ax[2].legend(loc="upper right", fontsize=8)
    fig.suptitle("carangiformSpeed: speedPI on the frequency")
    fig.tight_layout()
    fig.savefig(output, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("case", nargs="?", default=".")
    parser.add_argument("-o", "--output", default="control.png")
    swimfoam.response.add_arguments(parser, 0.02, "settling band, fraction of the command", 4)
    args = parser.parse_args()

    control, perf, mean, rows = analyse(args.case, args.band, args.tail)
    print("segment [s]    U* [m/s]  settling [s]  overshoot  steady error"
          "  ripple  f [Hz]  P_in [W]")
    for r in rows:
        print("%5.1f-%-5.1f  %8.3f  %12.2f  %8.1f %%  %10.2f %%  %4.1f %%  %6.3f  %.3e"
              % (r["start"], r["end"], r["command"], r["settling"],
                 100*r["overshoot"], 100*r["error"], 100*r["ripple"],
                 r["frequency"], r["power"]))
    plot(control, perf, mean, os.path.join(args.case, args.output))
    print("wrote", os.path.join(args.case, args.output))


if __name__ == "__main__":
    main()
