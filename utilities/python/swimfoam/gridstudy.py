#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""A grid-convergence study of a tutorial: the case on systematically refined
meshes (its Allrun's -refine R), one level after the other, resumable; the
headline quantities of the last complete kinematic period of each level
from swimmingPerformance's cycles.dat; the results file and the GCI table
(swimfoam.gci, Celik et al. 2008).

    python3 -m swimfoam.gridstudy run --tutorial DIR --work DIR
            --levels R1 R2 R3 [...] [--end-time T] [--quantities Q ...]
            [--dimension D] [--allrun OPTION ...]
        each level R in WORK/refine<R>: a fresh copy of the tutorial meshed
        by its './Allrun -meshOnly -refine R' (file 'meshed' when done),
        endTime T set in system/controlDict, then the solver of
        system/controlDict from the latest written time (log.<solver>,
        log.<solver>.2 ... for the restarts) until endTime; a level already
        at endTime is not run again, a case kept from an interrupted run
        continues. After each level: the table (below). The levels run in
        the order given; the driver stops after the level that 'stop' ended
    python3 -m swimfoam.gridstudy table --work DIR [--quantities Q ...]
            [--dimension D]
        WORK/gridConvergence.dat: one row per level (columns named in its
        header: refine, cells, h, steps, cpuTime, tStart, tEnd, steady,
        dU, then the quantities), updated from every finished level and
        keeping the rows of levels whose case folder is gone; and
        WORK/gridConvergence.md: the values, the observed order, the
        extrapolated value and the GCI (also with the order capped at the
        schemes' formal 2) of every quantity on the three
        finest levels (and every coarser triplet, the check of the
        asymptotic range)
    python3 -m swimfoam.gridstudy periods --work DIR [--quantity Q]
        the cycle mean of Q (default U) in every period of every finished
        level still on disk, and the three-mesh estimate of each period on
        the three finest levels (a markdown table on stdout): where in the
        run the meshes part
    python3 -m swimfoam.gridstudy stop --work DIR
        end the running level cleanly: stopAt writeNow in its controlDict
        (the solver writes its state and stops at the next time step; a
        later 'run' continues from there) and no further level

Defaults: the quantities U Pin etaFroude St (cycles.dat columns), D = 2,
the tutorial's own endTime. h = (1/cells)^(1/D) (only ratios enter); cells
counts both meshes of an overset case (all cells of constant/polyMesh);
cpuTime and steps come from the case's solverIterations function object
'solverCost' (series.solver_cost), 0 without one; dU is the relative
change of the cycle-mean U from the cycle before the last.
"""

import argparse
import math
import os
import shutil
import subprocess
import sys

from . import dictionary, gci
from .errors import InputError, run_main
from .fields import read_label_list
from .series import last_step_time, read_series, solver_cost
from .tables import read_table

QUANTITIES = ("U", "Pin", "etaFroude", "St")
FORMAL_ORDER = 2            # the schemes' (second-order space and time)
FIXED_COLUMNS = ("refine", "cells", "h", "steps", "cpuTime", "tStart",
                 "tEnd", "steady", "dU")
RESULTS = "gridConvergence.dat"
TABLE = "gridConvergence.md"
STOP = "stop"


def level_name(refine):
    """The case folder of a level: refine<R> with R as given (1.414)."""
    return "refine%s" % refine


def latest_time(case):
    """The latest written time of the case (foamListTimes), 0 if none."""
    exe = shutil.which("foamListTimes")
    if exe is None:
        raise InputError("foamListTimes", None,
                         "not found: source swimFoam's etc/bashrc")
    result = subprocess.run([exe, "-case", case, "-latestTime"],
                            capture_output=True, text=True)
    words = result.stdout.split()
    return float(words[-1]) if result.returncode == 0 and words else 0.0


def reached_time(case):
    """How far the case's run got: its latest written time, or the time of
    its last step where that was not written."""
    return max(latest_time(case), last_step_time(case))


def fresh_case(tutorial, case, refine, allrun):
    """A copy of the tutorial in case, cleaned and meshed at refine."""
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(tutorial, case, symlinks=True)
    if os.access(os.path.join(case, "Allclean"), os.X_OK):
        subprocess.run(["./Allclean"], cwd=case, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(case, "log.Allrun"), "w") as log:
        done = subprocess.run(
            ["./Allrun", "-meshOnly", "-refine", str(refine), *allrun],
            cwd=case, stdout=log, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        raise InputError(os.path.join(case, "log.Allrun"), None,
                         "the tutorial's Allrun -meshOnly -refine %s failed"
                         % refine)
    open(os.path.join(case, "meshed"), "w").close()


def solver_log(case, solver):
    """log.<solver> for the first run, log.<solver>.<n> for restart n."""
    path = os.path.join(case, "log." + solver)
    n = 1
    while os.path.exists(path):
        n += 1
        path = os.path.join(case, "log.%s.%d" % (solver, n))
    return path


def run_level(tutorial, work, refine, end_time, allrun):
    """Mesh (once) and run one level to endTime; True if it got there."""
    case = os.path.join(work, level_name(refine))
    if not os.path.isfile(os.path.join(case, "meshed")):
        print("gridstudy: %s: meshing (./Allrun -meshOnly -refine %s)"
              % (case, refine), flush=True)
        fresh_case(tutorial, case, refine, allrun)
    control = os.path.join(case, "system", "controlDict")
    if end_time is not None:
        dictionary.foam_dictionary(control, "-entry", "endTime", "-set",
                                   repr(end_time))
    dictionary.foam_dictionary(control, "-entry", "stopAt", "-set",
                               "endTime")
    target = dictionary.scalar(control, "endTime")
    tolerance = 1e-9*max(1.0, target)
    if reached_time(case) >= target - tolerance:
        return True
    start = latest_time(case)
    solver = dictionary.word(control, "application")
    log = solver_log(case, solver)
    print("gridstudy: %s: %s from t = %g to %g, log %s"
          % (case, solver, start, target, os.path.basename(log)), flush=True)
    with open(os.path.join(work, "running"), "w") as f:
        f.write(case + "\n")
    try:
        with open(log, "w") as out:
            done = subprocess.run([solver, "-case", case], stdout=out,
                                  stderr=subprocess.STDOUT)
    finally:
        os.remove(os.path.join(work, "running"))
    if done.returncode != 0:
        raise InputError(log, None, "%s failed (exit status %d)"
                         % (solver, done.returncode))
    return reached_time(case) >= target - tolerance


def level_row(case, refine, quantities, dimension):
    """The results row of a level that reached its endTime."""
    cells = int(read_label_list(
        os.path.join(case, "constant", "polyMesh", "owner")).max()) + 1
    cycles = read_series(case, "swimPerf", "cycles.dat").records()
    if not cycles:
        raise InputError(case, None, "no complete cycle in postProcessing/"
                         "swimPerf/*/cycles.dat")
    missing = [q for q in quantities if q not in cycles[-1]]
    if missing:
        raise InputError(case, None, "cycles.dat has no column %s"
                         % " ".join(missing))
    last = cycles[-1]
    before = cycles[-2]["U"] if len(cycles) > 1 else float("nan")
    cpu, steps = solver_cost(case)
    row = {"refine": float(refine), "cells": cells,
           "h": gci.cell_size(cells, dimension), "steps": steps,
           "cpuTime": cpu, "tStart": last["tStart"], "tEnd": last["tEnd"],
           "steady": last["steady"],
           "dU": (last["U"] - before)/last["U"] if last["U"] else math.nan}
    for q in quantities:
        row[q] = last[q]
    return row


def read_results(path):
    """The rows of an existing results file by refine (a dict of dicts)."""
    if not os.path.isfile(path):
        return {}
    return {row["refine"]: row for row in read_table(path).records()}


def write_results(path, rows, quantities):
    columns = FIXED_COLUMNS + tuple(quantities)
    with open(path, "w") as f:
        f.write("# grid-convergence study: one row per mesh level; the "
                "quantities are the means of the last complete period "
                "[tStart, tEnd] (swimmingPerformance cycles.dat); h = "
                "(1/cells)^(1/D); cpuTime [s] and steps of the solver; dU "
                "the relative change of U from the period before\n")
        f.write("# " + " ".join(columns) + "\n")
        for refine in sorted(rows):
            f.write(" ".join("%.10g" % rows[refine][c] for c in columns)
                    + "\n")


def estimate_lines(rows, quantities):
    """The markdown lines of the GCI table."""
    levels = sorted(rows.values(), key=lambda r: r["h"])
    lines = ["| level (refine, fine to coarse) | " + " | ".join(
                 "%g" % r["refine"] for r in levels) + " |",
             "|---|" + "---|"*len(levels),
             "| cells | " + " | ".join("%d" % r["cells"] for r in levels)
             + " |",
             "| steps | " + " | ".join("%d" % r["steps"] for r in levels)
             + " |",
             "| CPU [s] | " + " | ".join("%.0f" % r["cpuTime"]
                                        for r in levels) + " |",
             "| period | " + " | ".join("[%g, %g]" % (r["tStart"], r["tEnd"])
                                       for r in levels) + " |",
             "| dU over the last period | " + " | ".join(
                 "%+.2f %%" % (100*r["dU"]) for r in levels) + " |"]
    for q in quantities:
        lines.append("| %s | " % q + " | ".join(
            "%.5g" % r[q] for r in levels) + " |")
    lines.append("")
    if len(levels) < 3:
        lines.append("(%d level(s) finished: the GCI needs three)"
                     % len(levels))
        return lines
    lines += ["| quantity | meshes (refine, fine to coarse) | value ± GCI | GCI | observed "
              "order p | GCI at p <= %g | extrapolated | e_a | e_ext | "
              "convergence |" % FORMAL_ORDER,
              "|---|---|---|---|---|---|---|---|---|---|"]
    for q in quantities:
        estimates = gci.triplets([r["h"] for r in levels],
                                 [r[q] for r in levels])
        for k, e in enumerate(estimates):
            names = ", ".join("%g" % r["refine"] for r in levels[k:k + 3])
            lines.append(
                "| %s | %s | %.5g ± %.2g | %.2f %% | %.2f | %.2f %% | %.5g "
                "| %.2f %% | %.2f %% | %s |"
                % (q, names, e.phi[0], e.gci*abs(e.phi[0]), 100*e.gci, e.p,
                   100*gci.gci_at_order(e, FORMAL_ORDER), e.phi_ext,
                   100*e.e_a, 100*e.e_ext, e.convergence))
    return lines


def table(work, quantities, dimension):
    """Update the results file from the finished levels; write the GCI
    table; return its lines."""
    path = os.path.join(work, RESULTS)
    rows = read_results(path)
    for refine, case in finished_levels(work):
        rows[refine] = level_row(case, refine, quantities, dimension)
    write_results(path, rows, quantities)
    lines = estimate_lines(rows, quantities)
    with open(os.path.join(work, TABLE), "w") as f:
        f.write("\n".join(lines) + "\n")
    return lines


def finished_levels(work):
    """(refine, case) of every level case in work that reached its
    endTime, by refine."""
    found = []
    for entry in os.listdir(work):
        case = os.path.join(work, entry)
        if not entry.startswith("refine") or not os.path.isfile(
                os.path.join(case, "meshed")):
            continue
        end = dictionary.scalar(os.path.join(case, "system", "controlDict"),
                                "endTime")
        if reached_time(case) >= end - 1e-9*max(1.0, end):
            found.append((float(entry[len("refine"):]), case))
    return sorted(found)


def period_lines(work, quantity, dimension):
    """The markdown lines of the per-period table of one quantity."""
    levels = finished_levels(work)
    if len(levels) < 3:
        raise InputError(work, None, "three finished levels needed, %d "
                         "found" % len(levels))
    finest = levels[-3:]
    sizes, means = [], []
    for refine, case in finest:
        cells = int(read_label_list(os.path.join(
            case, "constant", "polyMesh", "owner")).max()) + 1
        sizes.append(gci.cell_size(cells, dimension))
        means.append(read_series(case, "swimPerf", "cycles.dat").records())
    n = min(len(m) for m in means)
    lines = ["| period | " + " | ".join(
                 "%s, refine %g" % (quantity, r) for r, _ in finest)
             + " | convergence | p | GCI | extrapolated |",
             "|---|" + "---|"*(len(finest) + 4)]
    for k in range(n):
        values = [m[k][quantity] for m in means]
        e = gci.three_grid(sizes, values)
        lines.append("| [%g, %g] | " % (means[0][k]["tStart"],
                                        means[0][k]["tEnd"])
                     + " | ".join("%.5g" % v for v in values)
                     + " | %s | %.2f | %.2f %% | %.5g |"
                     % (e.convergence, e.p, 100*e.gci, e.phi_ext))
    return lines


def stop(work):
    """stopAt writeNow in the running level; no further level."""
    open(os.path.join(work, STOP), "w").close()
    running = os.path.join(work, "running")
    if not os.path.isfile(running):
        print("gridstudy: no level running; the next 'run' is not stopped")
        os.remove(os.path.join(work, STOP))
        return
    with open(running) as f:
        case = f.read().strip()
    dictionary.foam_dictionary(os.path.join(case, "system", "controlDict"),
                               "-entry", "stopAt", "-set", "writeNow")
    print("gridstudy: %s: stopAt writeNow (it writes and stops at the next "
          "step)" % case)


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python3 -m swimfoam.gridstudy",
        description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run the levels, then the table")
    run.add_argument("--tutorial", required=True)
    run.add_argument("--levels", nargs="+", required=True,
                     help="the -refine factors, e.g. 1 1.414 2")
    run.add_argument("--end-time", type=float, default=None)
    run.add_argument("--allrun", nargs="*", default=[],
                     help="further options of the tutorial's Allrun")
    show = sub.add_parser("table", help="the results file and GCI table")
    halt = sub.add_parser("stop", help="end the running level cleanly")
    history = sub.add_parser("periods", help="every period's estimate")
    history.add_argument("--quantity", default="U")
    history.add_argument("--dimension", type=int, default=2,
                         choices=(1, 2, 3))
    for p in (run, show, halt, history):
        p.add_argument("--work", required=True)
    for p in (run, show):
        p.add_argument("--quantities", nargs="+", default=list(QUANTITIES))
        p.add_argument("--dimension", type=int, default=2, choices=(1, 2, 3))
    args = parser.parse_args(argv)
    work = os.path.abspath(args.work)
    if args.command == "stop":
        stop(work)
        return 0
    if args.command == "periods":
        print("\n".join(period_lines(work, args.quantity, args.dimension)))
        return 0
    os.makedirs(work, exist_ok=True)
    if args.command == "run":
        tutorial = os.path.abspath(args.tutorial)
        if not os.access(os.path.join(tutorial, "Allrun"), os.X_OK):
            raise InputError(tutorial, None, "not a tutorial (no Allrun)")
        for refine in args.levels:
            try:
                if not float(refine) > 0:
                    raise ValueError
            except ValueError:
                raise InputError("--levels", None, "positive numbers, not "
                                 "'%s'" % refine) from None
        if os.path.exists(os.path.join(work, STOP)):
            os.remove(os.path.join(work, STOP))
        for refine in args.levels:
            finished = run_level(tutorial, work, refine, args.end_time,
                                 args.allrun)
            print("\n".join(table(work, args.quantities, args.dimension)),
                  flush=True)
            if not finished or os.path.exists(os.path.join(work, STOP)):
                print("gridstudy: stopped at level %s (resumable: run "
                      "again)" % refine)
                return 1
        return 0
    print("\n".join(table(work, args.quantities, args.dimension)))
    return 0


if __name__ == "__main__":
    sys.exit(run_main(main))
