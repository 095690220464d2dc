#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Compare a finished selfPropelledEel2D run with Carling et al. (1998).

Reads the swimmingPerformance output of the run,
postProcessing/swimPerf/<time>/{swimmingPerformance,cycles}.dat (restart
segments joined), and the
published values and tolerances of referenceData.dat, and for the last
complete body-wave period computes

    slip                 U/V, the cycle-mean swimming speed over the speed
                         of the body wave V = f lambda (cycles.dat 'slip')
    forceAmplitudeRatio  the oscillation amplitude (max - min)/2 of the net
                         force along the swimming direction over that of the
                         lateral force, both over the last period
                         (swimmingPerformance.dat 'F' and 'Flat')

prints the table "quantity measured published deviation" (with the
tolerance and a verdict) and writes it as Markdown to the file given by
--markdown. Also printed, not compared (no published value): the two force
amplitudes, the change of the cycle-mean speed over the last period and the
Reynolds number.

Exit status: 0 when every deviation is within its tolerance, 1 when one
exceeds it, 2 when the run's output is missing or incomplete.

Usage:
    validate.py [--case DIR] [--reference FILE] [--markdown FILE]
"""

import argparse
import math
import os
import sys

import swimfoam  # swimFoam's utilities/python (etc/bashrc)


def read_reference(path):
    """{quantity: (published, tolerance)} from referenceData.dat."""
    reference = {}
    with open(path) as f:
        for line in f:
            words = line.split("#")[0].split()
            if len(words) == 3:
                reference[words[0]] = (float(words[1]), float(words[2]))
    return reference


def amplitude(values):
    return 0.5*(max(values) - min(values))


def plot_forces(steps, cycles, path):
    """Net forward and lateral force against t/T, the last period shaded."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    period = cycles[-1]["tEnd"] - cycles[-1]["tStart"]
    t = [r["time"]/period for r in steps]
    fig, ax = plt.subplots(figsize=(8, 3.6))
    ax.plot(t, [r["F"] for r in steps], "C0-", lw=0.8,
            label="net force along the swimming direction")
    ax.plot(t, [r["Flat"] for r in steps], "C1-", lw=0.8,
            label="lateral force")
    ax.axvspan(cycles[-1]["tStart"]/period, cycles[-1]["tEnd"]/period,
               color="0.9", label="last period (compared)")
    ax.axhline(0, color="0.5", lw=0.5)
    ax.set_xlabel("t/T")
    ax.set_ylabel("force [N per kg/m$^3$]")
    ax.set_title("selfPropelledEel2D: forces on the body")
    ax.legend(loc="upper right", fontsize="small")
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print("validate.py: wrote %s" % path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", default=".")
    parser.add_argument("--reference", default=None,
                        help="default: referenceData.dat beside this script")
    parser.add_argument("--markdown", default="validation.md")
    parser.add_argument("--plot", default=None,
                        help="also draw the force histories to this PNG")
    args = parser.parse_args()
    reference = read_reference(args.reference or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "referenceData.dat"))

    folder = os.path.join(args.case, "postProcessing", "swimPerf")
    try:
        steps = swimfoam.read_series(args.case, "swimPerf",
                                     "swimmingPerformance.dat").records()
        cycles = swimfoam.read_series(args.case, "swimPerf",
                                      "cycles.dat").records()
    except OSError as error:
        print("validate.py: %s" % error, file=sys.stderr)
        return 2
    if len(cycles) < 2:
        print("validate.py: fewer than two complete periods in %s" % folder,
              file=sys.stderr)
        return 2
    last, before = cycles[-1], cycles[-2]
    window = [r for r in steps if last["tStart"] < r["time"] <= last["tEnd"]]
    if len(window) < 10 or not all(
            math.isfinite(r[k]) for r in window for k in ("F", "Flat")):
        print("validate.py: no finite force history over the last period",
              file=sys.stderr)
        return 2

    forward = amplitude([r["F"] for r in window])
    lateral = amplitude([r["Flat"] for r in window])
    measured = {"slip": last["slip"], "forceAmplitudeRatio": forward/lateral}
    labels = {
        "slip": "U/V (final mean speed / body-wave speed)",
        "forceAmplitudeRatio": "forward/lateral force oscillation amplitude",
    }

    rows, failed = [], False
    for key in ("slip", "forceAmplitudeRatio"):
        published, tolerance = reference[key]
        deviation = (measured[key] - published)/published
        ok = math.isfinite(deviation) and abs(deviation) <= tolerance
        failed |= not ok
        rows.append((labels[key], "%.4g" % measured[key], "%.4g" % published,
                     "%+.1f %%" % (100*deviation), "%.0f %%" % (100*tolerance),
                     "ok" if ok else "FAIL"))

    header = ("quantity", "measured", "published", "deviation", "tolerance",
              "")
    widths = [max(len(r[i]) for r in rows + [header]) for i in range(6)]
    line = lambda r: "  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip()
    notes = [
        "last complete period: t = %g to %g s (cycle %d)"
        % (last["tStart"], last["tEnd"], last["cycle"]),
        "cycle-mean speed %.5g m/s, change from the period before %+.2f %%"
        % (last["U"], 100*(last["U"] - before["U"])/last["U"]),
        "Re = U L/nu = %.0f, St = %.3f" % (last["Re"], last["St"]),
        "force amplitudes (per unit density, span 0.1 L): forward %.4g N, "
        "lateral %.4g N" % (forward, lateral),
    ]
    print(line(header))
    for r in rows:
        print(line(r))
    for n in notes:
        print("  " + n)

    with open(args.markdown, "w") as f:
        f.write("# selfPropelledEel2D validation\n\n")
        f.write("Against Carling, Williams & Bowtell (1998), J. Exp. Biol. "
                "201, 3143-3166 (Summary).\n\n")
        f.write("| " + " | ".join(header[:5]) + " | verdict |\n")
        f.write("|" + "---|"*6 + "\n")
        for r in rows:
            f.write("| " + " | ".join(r) + " |\n")
        f.write("\n" + "".join("- %s\n" % n for n in notes))
    print("validate.py: wrote %s" % args.markdown)
    if args.plot:
        plot_forces(steps, cycles, args.plot)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
