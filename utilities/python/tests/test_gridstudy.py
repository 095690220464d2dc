# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Tests of swimfoam.gridstudy's results file and GCI table on planted level
cases: each a finished run (its endTime written) with a mesh of N cells
(polyMesh/owner), the cycles of swimmingPerformance and the solver cost;
the last cycle's U = U0 + C h^2, h = N^(-1/2), so the table must give the
order 2 and the limit U0, and a level whose folder is removed stays in the
results file (run by ctest as "python: swimfoam")."""

import math
import os
import shutil

import pytest

from swimfoam import gridstudy
from swimfoam.tables import read_table

U0, C = 0.45, 300.0
CELLS = {"0.707": 4000, "1": 8000, "1.414": 16000, "2": 32000}


def u_of(cells):
    return U0 + C/cells          # C h^2, h = cells^(-1/2)


def plant_level(work, refine, cells, end=4):
    case = os.path.join(work, "refine" + refine)
    for sub in ("system", "constant/polyMesh", "%g" % end,
                "postProcessing/swimPerf/0", "postProcessing/solverCost/0"):
        os.makedirs(os.path.join(case, sub))
    with open(os.path.join(case, "system", "controlDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; "
                "object controlDict; }\napplication overPimpleDyMFoam;\n"
                "startTime 0; endTime %g; deltaT 0.01;\n" % end)
    with open(os.path.join(case, "constant", "polyMesh", "owner"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class labelList; "
                "object owner; }\n%d\n(\n" % (2*cells))
        f.write("".join("%d\n%d\n" % (c, c) for c in range(cells)) + ")\n")
    u = u_of(cells)
    with open(os.path.join(case, "postProcessing", "swimPerf", "0",
                           "cycles.dat"), "w") as f:
        f.write("# cycle tStart [s] tEnd [s] U [m/s] Pin [W] etaFroude [-] "
                "St [-] steady [-]\n")
        for k in range(end):
            # the last but one cycle 1 % slower than the last
            speed = u*(0.99 if k == end - 2 else 1.0 if k == end - 1 else 0.5)
            f.write("%d %d %d %.15g %.15g 0.35 %.15g 1\n"
                    % (k, k, k + 1, speed, 2*speed**3, 0.2/speed))
    with open(os.path.join(case, "postProcessing", "solverCost", "0",
                           "solverIterations.dat"), "w") as f:
        f.write("# Time p_solves p_iters p_min p_max p_final cpuTime "
                "clockTime\n")
        for k in range(10):
            f.write("%g 2 20 10 10 1e-4 %g 0.1\n" % (0.1*(k + 1), cells/1e4))
    open(os.path.join(case, "meshed"), "w").close()
    return case


def add_steps(case, *times):
    """Append steps ending at the given times to a planted level's
    solverCost record (as a continued run that wrote no fields there)."""
    with open(os.path.join(case, "postProcessing", "solverCost", "0",
                           "solverIterations.dat"), "a") as f:
        f.writelines("%g 2 20 10 10 1e-4 1 0.1\n" % t for t in times)


@pytest.fixture
def work(tmp_path):
    if shutil.which("foamListTimes") is None:
        pytest.skip("no foamListTimes (source swimFoam's etc/bashrc)")
    for refine, cells in CELLS.items():
        plant_level(str(tmp_path), refine, cells)
    return str(tmp_path)


def test_results_file_and_gci_of_planted_levels(work):
    lines = gridstudy.table(work, ["U", "Pin", "St"], 2)
    rows = read_table(os.path.join(work, gridstudy.RESULTS)).records()
    assert [r["refine"] for r in rows] == [0.707, 1, 1.414, 2]
    for r in rows:
        cells = CELLS["%g" % r["refine"]]
        assert r["cells"] == cells
        assert r["h"] == pytest.approx(cells**-0.5, rel=1e-9)
        assert r["U"] == pytest.approx(u_of(cells), rel=1e-9)
        assert r["steps"] == 10
        assert r["cpuTime"] == pytest.approx(10*cells/1e4, rel=1e-9)
        assert (r["tStart"], r["tEnd"]) == (3, 4)
        assert r["dU"] == pytest.approx(0.01, rel=1e-9)
    table = "\n".join(lines)
    assert open(os.path.join(work, gridstudy.TABLE)).read() == table + "\n"
    # U = U0 + C h^2 on every triplet: order 2.00, the limit U0, and the
    # fine-grid GCI 1.25 |U1 - U0|/U1, finest triplet first
    u_rows = [line for line in lines
              if line.startswith("| U |") and "±" in line]
    assert len(u_rows) == 2
    cells = u_rows[0].split("|")
    assert cells[2].strip() == "2, 1.414, 1"
    assert cells[5].strip() == "2.00"
    assert float(cells[7]) == pytest.approx(U0, rel=1e-4)
    u1 = u_of(CELLS["2"])
    assert float(cells[4].strip(" %")) == pytest.approx(
        100*1.25*(u1 - U0)/u1, abs=0.006)
    # p = 2 observed: the capped GCI is the GCI
    assert cells[6].strip() == cells[4].strip()
    assert cells[10].strip() == "monotonic"
    assert u_rows[1].split("|")[2].strip() == "1.414, 1, 0.707"


def test_results_outlive_the_case_folders(work):
    gridstudy.table(work, ["U"], 2)
    shutil.rmtree(os.path.join(work, "refine0.707"))
    gridstudy.table(work, ["U"], 2)
    rows = read_table(os.path.join(work, gridstudy.RESULTS)).records()
    assert [r["refine"] for r in rows] == [0.707, 1, 1.414, 2]
    assert rows[0]["U"] == pytest.approx(u_of(CELLS["0.707"]), rel=1e-9)


def test_unfinished_level_is_left_out(work):
    # a level whose latest time is short of its endTime is still running
    case = plant_level(work, "2.828", 64000, end=4)
    shutil.rmtree(os.path.join(case, "4"))
    os.makedirs(os.path.join(case, "3.5"))
    gridstudy.table(work, ["U"], 2)
    rows = read_table(os.path.join(work, gridstudy.RESULTS)).records()
    assert 2.828 not in [r["refine"] for r in rows]
    assert math.isclose(rows[-1]["refine"], 2)


def test_level_ended_between_write_times_is_counted(work):
    # a continued run that reached its endTime without writing it: the
    # latest written time is short, its last step (solverCost) is not
    case = plant_level(work, "2.828", 64000, end=4)
    shutil.rmtree(os.path.join(case, "4"))
    os.makedirs(os.path.join(case, "3.9687"))
    add_steps(case, 3.99, 4)
    gridstudy.table(work, ["U"], 2)
    rows = read_table(os.path.join(work, gridstudy.RESULTS)).records()
    assert math.isclose(rows[-1]["refine"], 2.828)
    assert rows[-1]["U"] == pytest.approx(u_of(64000), rel=1e-9)
    # one step short of endTime is not there yet
    case = plant_level(work, "4", 128000, end=4)
    shutil.rmtree(os.path.join(case, "4"))
    add_steps(case, 3.99)
    gridstudy.table(work, ["U"], 2)
    rows = read_table(os.path.join(work, gridstudy.RESULTS)).records()
    assert 4 not in [r["refine"] for r in rows]


def test_every_period_on_the_three_finest_levels(work):
    # each period's U is the last one's times a factor, so still
    # factor (U0 + C h^2): order 2 and the limit factor U0 in every row
    lines = gridstudy.period_lines(work, "U", 2)
    assert lines[0].startswith("| period | U, refine 1 | U, refine 1.414 "
                               "| U, refine 2 |")
    rows = [line.split("|") for line in lines[2:]]
    assert [r[1].strip() for r in rows] == ["[0, 1]", "[1, 2]", "[2, 3]",
                                            "[3, 4]"]
    for r, factor in zip(rows, (0.5, 0.5, 0.99, 1.0)):
        assert r[5].strip() == "monotonic"
        assert r[6].strip() == "2.00"
        assert float(r[8]) == pytest.approx(factor*U0, rel=1e-4)
