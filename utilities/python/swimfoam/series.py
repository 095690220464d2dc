# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""A postProcessing file joined over the segments of a restarted run.

A run started at time t0 writes postProcessing/<name>/<t0>/<file>. After a
restart at t_r a new folder <t_r> begins: the earlier segment keeps its rows
up to t_r (time steps by their time, cycles by their end), its later rows,
if that run went on past its last write, are superseded by the restart.
"""

import os

import math

import numpy as np

from .tables import Table, read_table

# The column that orders a file's rows in time, where it is not "time"
KEYS = {"cycles.dat": "tEnd", "force.dat": "Time", "moment.dat": "Time",
        "solverIterations.dat": "Time"}


def segments(case, name, filename):
    """(start time, path) of <file> in every start-time folder of
    postProcessing/<name>, in time order. An empty file (a restarted run
    that has not flushed its first line yet) is no segment."""
    directory = os.path.join(case, "postProcessing", name)
    found = []
    if not os.path.isdir(directory):
        return found
    for entry in os.listdir(directory):
        try:
            start = float(entry)
        except ValueError:
            continue
        path = os.path.join(directory, entry, filename)
        if os.path.isfile(path) and os.path.getsize(path) > 0:
            found.append((start, path))
    return sorted(found)


def join(parts, key="time"):
    """One Table of [(start time, Table)] in time order: each part keeps
    its rows with key <= the next part's start time."""
    kept = []
    for i, (start, table) in enumerate(parts):
        if i + 1 < len(parts):
            restart = parts[i + 1][0]
            table = table.select(
                table[key] <= restart + 1e-9*max(1.0, abs(restart)))
        kept.append(table)
    if not kept:
        return Table({})
    names = kept[0].names
    for table in kept[1:]:
        if table.names != names:
            raise ValueError("%s: columns %s differ from %s's %s"
                             % (table.path, table.names, kept[0].path, names))
    return Table({n: np.concatenate([t[n] for t in kept]) for n in names},
                 kept[0].path, kept[0].header)


def read_series(case, name, filename, key=None):
    """postProcessing/<name>/*/<filename> of the case joined in time
    (key: the ordering column; default from KEYS, else time)."""
    parts = [(start, read_table(path))
             for start, path in segments(case, name, filename)]
    if not parts:
        raise FileNotFoundError(
            "no postProcessing/%s/<time>/%s in %s" % (name, filename, case))
    return join(parts, key or KEYS.get(filename, "time"))


def body_history(case, swimmer=None):
    """The swimmerMotion body history (body.dat) of the case, joined: of
    its one swimmer, or of the named swimmer of a school
    (postProcessing/swimmerMotion/<swimmer>/<time>/body.dat)."""
    name = "swimmerMotion" if swimmer is None else "swimmerMotion/" + swimmer
    return read_series(case, name, "body.dat")


def performance_name(swimmer=None):
    """The swimmingPerformance function object's name: swimPerf of a case's
    one swimmer, swimPerf<Swimmer> of a school's swimmer (the schools/
    tutorials' convention: swimPerfLeader)."""
    return "swimPerf" if swimmer is None else "swimPerf" + swimmer[:1].upper() + swimmer[1:]


def performance_history(case, swimmer=None):
    """(steps, cycles): the swimmingPerformance tables of the case's one
    swimmer, or of the named swimmer of a school (performance_name), per
    time step (swimmingPerformance.dat) and per period (cycles.dat), each
    joined over restarts."""
    name = performance_name(swimmer)
    return (read_series(case, name, "swimmingPerformance.dat"),
            read_series(case, name, "cycles.dat"))


def solver_cost(case, name="solverCost"):
    """(processor seconds of the master rank, time steps) of the run, from
    the solverIterations function object <name> (one row per time step,
    its processor time since the previous row), joined over restarts;
    (0, 0) if the case has no such record."""
    try:
        table = read_series(case, name, "solverIterations.dat")
    except FileNotFoundError:
        return 0.0, 0
    return float(table["cpuTime"].sum()), table.rows()


def last_step_time(case, name="solverCost"):
    """The time the run's last step reached, from the solverIterations
    function object <name> (a run ends where no time may be written: a
    continued run's write times off the grid of its end time); -inf if the
    case has no such record."""
    try:
        table = read_series(case, name, "solverIterations.dat")
    except FileNotFoundError:
        return -math.inf
    return float(table["Time"][-1]) if table.rows() else -math.inf


def step_time(case, name="solverCost"):
    """The mean processor time [s] of the run's time steps but the first
    (which carries the set-up), from the solverIterations function object
    <name>, joined over restarts; nan with fewer than two steps."""
    cpu = read_series(case, name, "solverIterations.dat")["cpuTime"]
    return float(cpu[1:].mean()) if len(cpu) > 1 else float("nan")
