# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Step responses of a controlled run: the stretches of constant command
in a reference history, and per stretch the settling time, the overshoot
and the steady error of the controlled quantity.

    for a, b in command_segments(reference):
        r = step_response(t[a:b], y[a:b], reference[b - 1], before=y[a], band=0.02)

The plotting scripts of the control tutorials (control/carangiformSpeed,
control/carangiformStation, control/cownoseRayHeading) share them.
"""

import numpy as np


def command_segments(reference, tolerance=1e-9):
    """(start, end) index ranges, end exclusive, of every stretch where the
    reference stays constant (a jump is a change larger than tolerance
    between samples); stretches of one sample are left out."""
    reference = np.asarray(reference, dtype=float)
    jumps = np.flatnonzero(np.abs(np.diff(reference)) > tolerance) + 1
    starts = np.concatenate(([0], jumps))
    ends = np.concatenate((jumps, [len(reference)]))
    return [(int(a), int(b)) for a, b in zip(starts, ends) if b - a > 1]


def settling_time(t, y, command, band):
    """Time from t[0] after which |y - command| <= band for good; 0 if it
    is inside throughout, nan if it is outside at the last sample (not
    settled). Samples that are nan (a window not filled yet) count as
    outside."""
    t = np.asarray(t, dtype=float)
    inside = np.abs(np.asarray(y, dtype=float) - command) <= band
    if not inside[-1]:
        return float("nan")
    outside = np.flatnonzero(~inside)
    return 0.0 if not len(outside) else float(t[outside[-1] + 1] - t[0])


def overshoot(y, command, before):
    """How far y goes past the command in the direction of the step from
    `before` (>= 0, the units of y); 0 for no step."""
    direction = np.sign(command - before)
    if direction == 0:
        return 0.0
    return max(0.0, float(np.nanmax(direction*(np.asarray(y, dtype=float) - command))))


def step_response(t, y, command, before, band, tail):
    """The settling time (band: absolute, the units of y), the overshoot
    past the command (absolute), and the mean and standard deviation of
    y - command over the last `tail` seconds of the stretch."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    last = t >= t[-1] - tail
    return dict(settling=settling_time(t, y, command, band),
                overshoot=overshoot(y, command, before),
                error=float(np.nanmean(y[last] - command)),
                ripple=float(np.nanstd(y[last])))


def add_arguments(parser, band, band_help, tail):
    """A plotting script's --band (the settling band, default `band`,
    described by band_help) and --tail (the seconds at a stretch's end
    for the means, default `tail`)."""
    parser.add_argument("--band", type=float, default=band, help=band_help)
    parser.add_argument("--tail", type=float, default=tail,
                        help="seconds at a stretch's end for the means")
