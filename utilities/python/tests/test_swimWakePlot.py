# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""swimWakePlot's window origin: the swimmer's position at the drawn time."""

import os

import numpy as np

import scripts
from test_swimfoam import write_body

wp = scripts.load("swimWakePlot")


def test_position_at_the_drawn_time(tmp_path):
    # a running school: body.dat (x = t^2) goes on to 0.10 past the written
    # time 0.05; the window follows the swimmer as it was at 0.05
    case = str(tmp_path)
    write_body(os.path.join(case, "postProcessing", "swimmerMotion", "leader", "0",
                            "body.dat"), [0.01*k for k in range(1, 11)])
    shift, direction = wp.body_position(case, "leader", "0.05")
    assert abs(shift - 0.05**2) < 1e-15
    np.testing.assert_array_equal(direction, [-1, 0, 0])
    assert abs(wp.body_position(case, "leader")[0] - 0.1**2) < 1e-15
