#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Helpers of the mackerelStrouhalSweep tutorial (Allrun and sweep).

The tethered carangiform swimmer, L = 1 m in a uniform inflow U = 1 m/s,
tail excursion A = 2 a(1) L = 0.2 L, body wave lambda = 0.95 L:

    St = f A/U  ->  f = 5 St [Hz]  (St = 0: the rigid body, f = 1 Hz only
                                    sets the averaging window L/U)
    Re = U L/nu ->  nu = 1/Re [m^2/s]
    slip U/V = U/(f lambda) = A/(St lambda)

Commands:
    parameters ST RE [PERIODS]
        print "f nu maxDeltaT endTime nPeriods" for Allrun: the time step at
        most T/120, PERIODS periods (default max(2, ceil(3 f L/U)): about
        three flow-through times of the body)
    row CASE ST
        print the sweep.dat row of a finished run (the last complete cycle
        of postProcessing/swimPerf/<time>/cycles.dat, restarts joined)
    crossing SWEEP_DAT
        print St* (the linear zero of the cycle-mean net force between the
        first two St of opposite sign) or "none"; exit status 1 for none
    summary SWEEP_DAT RE [EBT_CSV]
        write summary.md beside SWEEP_DAT: the sweep table and the values
        at St* interpolated linearly (power, Froude efficiency, slip) next
        to the elongated-body estimates of swimEstimate (EBT_CSV, its
        elongatedBody.csv at the slip of St*)
    plot SWEEP_DAT PNG [SWEEP_DAT PNG-LABEL ...]
        mean force against St

The functions zero_crossing and interpolate_at are what the smoke test
checks on a synthetic sweep.
"""

import math
import os
import sys

import swimfoam  # swimFoam's utilities/python (etc/bashrc)

LENGTH = 1.0                # L [m]
SPEED = 1.0                 # U [m/s]
AMPLITUDE = 0.2*LENGTH      # A = 2 a(1) L, a(1) = 0.1
WAVELENGTH = 0.95*LENGTH    # lambda
STEPS_PER_PERIOD = 120

# The columns of sweep.dat, and the cycles.dat columns they come from
COLUMNS = ("St", "f", "F", "T", "D", "Fp", "Fv", "Pin", "etaFroude", "slip",
           "tStart", "tEnd")
CYCLE_NAMES = {"F": "F", "T": "T", "D": "D", "Fp": "Fp", "Fv": "Fv",
               "Pin": "Pin", "etaFroude": "etaFroude", "tStart": "tStart",
               "tEnd": "tEnd"}


def frequency(st):
    """f [Hz] of a Strouhal number; 1 Hz for the rigid body."""
    return st*SPEED/AMPLITUDE if st > 0 else 1.0


def slip(st):
    """U/V = U/(f lambda) at a Strouhal number."""
    return SPEED/(frequency(st)*WAVELENGTH) if st > 0 else float("nan")


def parameters(st, re, periods=None):
    """(f, nu, maxDeltaT, endTime, nPeriods) of one run."""
    if st < 0 or re <= 0:
        raise ValueError("St >= 0 and Re > 0 needed")
    f = frequency(st)
    n = int(periods) if periods else max(2, math.ceil(3*f*LENGTH/SPEED - 1e-9))
    if n < 1:
        raise ValueError("at least one period")
    period = 1/f
    return f, LENGTH*SPEED/re, period/STEPS_PER_PERIOD, n*period, n


def zero_crossing(st, force):
    """The index i of the first sign change force[i-1] -> force[i] (i >= 1)
    and St* by linear interpolation between those two points, or
    (None, None) without a sign change."""
    for i in range(1, len(st)):
        a, b = force[i - 1], force[i]
        if a == 0:
            return i - 1, st[i - 1]
        if (a < 0) != (b < 0) or b == 0:
            return i, st[i - 1] + (st[i] - st[i - 1])*(0 - a)/(b - a)
    return None, None


def interpolate_at(st, values, i, st_star):
    """Linear interpolation of values between the points i-1 and i at
    st_star."""
    w = (st_star - st[i - 1])/(st[i] - st[i - 1])
    return values[i - 1] + w*(values[i] - values[i - 1])


def read_sweep(path):
    """sweep.dat as a dict of column lists (columns named by its header)."""
    table = swimfoam.read_table(path)
    missing = [name for name in COLUMNS if name not in table]
    if missing:
        raise SystemExit("sweepTools.py: %s has no column %s"
                         % (path, " ".join(missing)))
    return {name: list(map(float, table[name])) for name in COLUMNS}


def row(case, st):
    """The sweep.dat row of a finished run at st."""
    try:
        cycles = swimfoam.read_series(case, "swimPerf", "cycles.dat")
    except FileNotFoundError as error:
        raise SystemExit("sweepTools.py: %s" % error)
    if not cycles.rows():
        raise SystemExit("sweepTools.py: no complete cycle in %s" % case)
    last = cycles.last()
    values = {"St": st, "f": frequency(st), "slip": slip(st)}
    for name, column in CYCLE_NAMES.items():
        values[name] = last[column]
    if st == 0:
        values["etaFroude"] = float("nan")
    return " ".join("%.8g" % values[name] for name in COLUMNS)


def table(data, force="", power=""):
    """The markdown table of the sweep's cycle means, one row per St, and a
    blank line; force and power: the units written in the headings."""
    f, p = (" " + force if force else ""), (" " + power if power else "")
    lines = [
        "| St | f [Hz] | <F>%s | <T>%s | <D>%s | <Fp>%s | <Fv>%s | <P_in>%s "
        "| eta_Froude | U/V |" % (f, f, f, f, f, p),
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for k in range(len(data["St"])):
        lines.append("| " + " | ".join(
            "%.4g" % data[name][k] for name in
            ("St", "f", "F", "T", "D", "Fp", "Fv", "Pin", "etaFroude", "slip")
        ) + " |")
    return lines + [""]


def summary(sweep_path, re, ebt_csv=None):
    """summary.md beside sweep.dat."""
    data = read_sweep(sweep_path)
    st = data["St"]
    i, st_star = zero_crossing(st, data["F"])
    lines = [
        "# mackerelStrouhalSweep at Re = %s" % re, "",
        "Cycle means over the last complete period of each run (St = 0: the "
        "time mean over the last L/U), per unit density (`rhoInf 1`), span "
        "0.1 L; F > 0 is net thrust.", "",
    ] + table(data, force="[N]", power="[W]")
    if i is None:
        lines.append("No sign change of <F> over the St swept: no St*.")
    else:
        at = {name: interpolate_at(st, data[name], i, st_star)
              for name in ("T", "D", "Pin", "etaFroude")}
        lines += [
            "Zero net force, linearly interpolated between St = %g and %g:"
            % (st[i - 1], st[i]), "",
            "| at St* | value |", "|---|---|",
            "| St* | %.4f |" % st_star,
            "| f* = St* U/A [Hz] | %.4f |" % frequency(st_star),
            "| slip U/V* = A/(St* lambda) | %.4f |" % slip(st_star),
            "| <T> = <D> [N] | %.4g, %.4g |" % (at["T"], at["D"]),
            "| input power <P_in> [W] | %.4g |" % at["Pin"],
            "| Froude efficiency (swimmingPerformance) | %.4f |"
            % at["etaFroude"],
        ]
        if ebt_csv:
            values = {name: column[0] for name, column
                      in swimfoam.read_csv(ebt_csv).items()}
            lines += [
                "| elongated-body theory eta_EBT = (1 + U/V)/2 | %.4f |"
                % values["etaEBT"],
                "| large-amplitude correction eta_EBT2 | %.4f |"
                % values["etaEBT2"],
            ]
    out = os.path.join(os.path.dirname(os.path.abspath(sweep_path)),
                       "summary.md")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("sweepTools.py: wrote %s" % out)


def plot(pairs):
    """Mean force against St of one or more sweeps: [(sweep.dat, label)],
    the image last."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    *sweeps, image = pairs
    fig, ax = plt.subplots(figsize=(6, 4))
    for k, path in enumerate(sweeps):
        data = read_sweep(path)
        label = os.path.basename(os.path.dirname(os.path.abspath(path)))
        ax.plot(data["St"], data["F"], "o-", color="C%d" % k,
                label="<F> " + label)
        ax.plot(data["St"], data["T"], "^--", color="C%d" % k, lw=0.8,
                label="<T> (thrust part)")
        ax.plot(data["St"], [-d for d in data["D"]], "v:", color="C%d" % k,
                lw=0.8, label="-<D> (drag part)")
        i, st_star = zero_crossing(data["St"], data["F"])
        if i is not None:
            ax.plot([st_star], [0], "k*", ms=12,
                    label="St* = %.3f" % st_star)
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_xlabel("St = f A/U")
    ax.set_ylabel("cycle-mean force [N per kg/m$^3$]  (> 0 thrust)")
    ax.set_title("tethered carangiform swimmer: cycle-mean force against St")
    ax.legend(fontsize="small")
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(image, dpi=120)
    print("sweepTools.py: wrote %s" % image)


def main(argv):
    if len(argv) < 2:
        raise SystemExit(__doc__)
    command, args = argv[1], argv[2:]
    if command == "parameters" and len(args) in (2, 3):
        try:
            values = parameters(float(args[0]), float(args[1]),
                                args[2] if len(args) == 3 else None)
        except ValueError as error:
            raise SystemExit("sweepTools.py: %s" % error)
        print(" ".join(repr(v) for v in values))
    elif command == "row" and len(args) == 2:
        print(row(args[0], float(args[1])))
    elif command == "crossing" and len(args) == 1:
        data = read_sweep(args[0])
        i, st_star = zero_crossing(data["St"], data["F"])
        print("none" if i is None else repr(st_star))
        return 1 if i is None else 0
    elif command == "summary" and len(args) in (2, 3):
        summary(*args)
    elif command == "plot" and len(args) >= 2:
        plot(args)
    else:
        raise SystemExit(__doc__)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
