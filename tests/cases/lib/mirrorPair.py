# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Case tests: two swimmers of a school that are mirror images about y = 0
(tests/cases/test_carangiformPair2D.sh, test_diamond2D.sh)."""

import numpy as np

import swimfoam


def mirror_differences(a, b, case="."):
    """The largest differences between swimmers a and b of a case, from
    OpenFOAM's forces function objects forces_<a>, forces_<b> and their
    body histories: axial forces (x) and speeds equal, lateral forces (y)
    opposite, each over the largest force (or speed) of a; and the largest
    lateral force of a over that scale (0 would make the check trivial).
    Prints them; returns {"axial", "lateral", "speed", "lateralShare"}."""
    fa, fb = (swimfoam.read_table(f"{case}/postProcessing/forces_{s}/0/force.dat")
              for s in (a, b))
    ba, bb = (swimfoam.body_history(case, s) for s in (a, b))
    assert fa.rows() == fb.rows() > 5, (fa.rows(), fb.rows())
    scale = np.abs(fa.array("total_x", "total_y")).max()
    u = np.abs(ba["speed"]).max()
    d = {"axial": np.abs(fa["total_x"] - fb["total_x"]).max()/scale,
         "lateral": np.abs(fa["total_y"] + fb["total_y"]).max()/scale,
         "speed": np.abs(ba["speed"] - bb["speed"]).max()/u,
         "lateralShare": np.abs(fa["total_y"]).max()/scale}
    print(f"{fa.rows()} steps; force scale {scale:.3e} N, lateral/scale {d['lateralShare']:.2f}; "
          f"relative differences: axial {d['axial']:.1e}, lateral (mirrored) {d['lateral']:.1e}, "
          f"speed {d['speed']:.1e}")
    return d
