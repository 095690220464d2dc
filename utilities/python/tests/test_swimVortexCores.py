# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Tests of swimVortexCores against a synthetic reverse Karman street of
Gaussian (Lamb-Oseen) vortices sampled on scattered points of two
resolutions (a jittered background grid with a finer block, as an overset
cut): the number, signs and positions of the cores, the spacings L_f, a_f
and the alternating one, the circulation, the threshold and window options
and the messages for bad input."""

import os

import numpy as np
import pytest

import scripts  # utilities/scripts as modules (this folder)
import swimfoam

vc = scripts.load("swimVortexCores")

# The street: L between vortices of one row, rows at v = +-A/2, staggered
# by L/2; Gaussian vortices omega = G/(pi rc^2) exp(-r^2/rc^2)
L, A, RC, GAMMA = 0.4, 0.12, 0.03, 0.02
POSITIVE = [(k*L, A/2) for k in range(4)]           # u = 0, 0.4, 0.8, 1.2
NEGATIVE = [(k*L + L/2, -A/2) for k in range(4)]    # u = 0.2, ..., 1.4


def points(seed=1):
    """A jittered grid of spacing 0.01 with a block of spacing 0.005 over
    0.3 <= u <= 0.9 (the background's points there left out)."""
    rng = np.random.default_rng(seed)

    def grid(u0, u1, v0, v1, h):
        uu, vv = np.meshgrid(np.arange(u0 + h/2, u1, h),
                             np.arange(v0 + h/2, v1, h))
        p = np.column_stack([uu.ravel(), vv.ravel()])
        return p + rng.uniform(-0.2*h, 0.2*h, p.shape)

    coarse = grid(-0.2, 1.6, -0.25, 0.25, 0.01)
    coarse = coarse[(coarse[:, 0] < 0.3) | (coarse[:, 0] > 0.9)]
    return np.vstack([coarse, grid(0.3, 0.9, -0.25, 0.25, 0.005)])


def vorticity(p, vortices):
    """vortices: (u, v, circulation, core radius)."""
    w = np.zeros(len(p))
    for u, v, g, rc in vortices:
        r2 = (p[:, 0] - u)**2 + (p[:, 1] - v)**2
        w += g/(np.pi*rc**2)*np.exp(-r2/rc**2)
    return w


def street(extra=()):
    return [(u, v, GAMMA, RC) for u, v in POSITIVE] + \
           [(u, v, -GAMMA, RC) for u, v in NEGATIVE] + list(extra)


def write_plane(path, p, w, names=("u", "v", "vorticity")):
    with open(path, "w") as out:
        out.write("# " + " ".join(names) + "\n")
        np.savetxt(out, np.column_stack([p[:, 0], p[:, 1], w]), fmt="%.10g")
    return str(path)


@pytest.fixture(scope="module")
def plane(tmp_path_factory):
    p = points()
    return write_plane(tmp_path_factory.mktemp("plane") / "wake.dat", p,
                       vorticity(p, street()))


def test_street_cores_and_spacings(plane, tmp_path, capsys):
    out, spc = tmp_path / "cores.dat", tmp_path / "spacings.dat"
    cores, values = vc.main([plane, "--output", str(out),
                             "--spacings", str(spc)])
    assert len(cores) == 8
    expected = sorted([(u, v, 1) for u, v in POSITIVE] +
                      [(u, v, -1) for u, v in NEGATIVE])
    for core, (u, v, sign) in zip(cores, expected):
        assert core.sign == sign
        assert abs(core.u - u) < 0.1*RC and abs(core.v - v) < 0.1*RC
        assert core.peak*sign > 0
        # the circulation region holds 1 - level = 95 % of a Gaussian's
        assert core.circulation == pytest.approx(sign*GAMMA, rel=0.10)
        assert core.circulation == pytest.approx(0.95*sign*GAMMA, rel=0.03)
    assert values["nPositive"] == 4 and values["nNegative"] == 4
    assert values["L_f"] == pytest.approx(L, rel=0.02)
    assert values["L_f_std"] < 0.02*L
    assert values["a_f"] == pytest.approx(A, rel=0.02)
    assert values["alternating"] == pytest.approx(L/2, rel=0.02)
    printed = capsys.readouterr().out
    assert f"L_f = {values['L_f']:.5g} m" in printed
    assert f"a_f = {values['a_f']:.5g} m" in printed

    # the files read back by name, with the one column definition
    table = swimfoam.read_table(str(out))
    assert table.names == [n for n, _, _ in vc.CORE_COLUMNS]
    assert list(table["sign"]) == [c.sign for c in cores]
    assert table["u"] == pytest.approx([c.u for c in cores])
    assert table["circulation"] == pytest.approx([c.circulation for c in cores])
    row = swimfoam.read_table(str(spc)).last()
    assert list(row) == [n for n, _, _ in vc.SPACING_COLUMNS]
    assert row["L_f"] == pytest.approx(values["L_f"])
    assert row["a_f"] == pytest.approx(values["a_f"])


def test_area_per_point_from_spacing():
    # the two resolutions' areas: h^2 = 1e-4 and 2.5e-5 m^2
    p = points()
    h = vc.local_spacing(p)
    assert np.median(h[p[:, 0] < 0.2]**2) == pytest.approx(1e-4, rel=0.03)
    inner = (p[:, 0] > 0.4) & (p[:, 0] < 0.8)
    assert np.median(h[inner]**2) == pytest.approx(2.5e-5, rel=0.03)


def test_threshold_drops_a_weak_vortex(tmp_path):
    # a weak positive vortex, peak 0.2 of the street's, away from the street
    p = points()
    weak = (0.6, -0.19, 0.2*GAMMA, RC)
    path = write_plane(tmp_path / "weak.dat", p, vorticity(p, street([weak])))
    cores, _ = vc.main([path])
    assert len(cores) == 8
    assert all(abs(c.v + 0.19) > 0.05 for c in cores)
    cores, _ = vc.main([path, "--threshold", "0.1"])
    assert len(cores) == 9
    found = [c for c in cores if abs(c.u - 0.6) < 0.1*RC and
             abs(c.v + 0.19) < 0.1*RC]
    assert len(found) == 1 and found[0].sign == 1
    assert found[0].circulation == pytest.approx(0.2*GAMMA, rel=0.10)


def test_window_halves_the_street(plane):
    cores, values = vc.main([plane, "--window", "-0.2", "0.7", "-0.25", "0.25"])
    assert len(cores) == 4
    assert sorted(round(c.u, 1) for c in cores) == [0.0, 0.2, 0.4, 0.6]
    assert values["L_f"] == pytest.approx(L, rel=0.02)
    # a window around one row keeps only that row: no a_f
    with pytest.raises(SystemExit) as error:
        vc.main([plane, "--window", "-0.2", "1.6", "0", "0.25"])
    assert "no core of negative sign" in str(error.value.code)


def test_min_points_and_link(plane):
    # each core has some tens of points: a minimum above that drops them all
    cores, _ = vc.main([plane, "--threshold", "0.3"])
    smallest = min(len(c.points) for c in cores)
    with pytest.raises(SystemExit):
        vc.main([plane, "--min-points", str(smallest + 10000)])
    # a link shorter than any spacing leaves single points: no core
    with pytest.raises(SystemExit) as error:
        vc.main([plane, "--link", "1e-4"])
    assert "no core of positive or negative sign" in str(error.value.code)


@pytest.mark.parametrize("value", ["0", "1.5", "1", "-0.2"])
def test_bad_threshold(plane, value):
    with pytest.raises(SystemExit) as error:
        vc.main([plane, "--threshold", value])
    message = str(error.value.code)
    assert "--threshold" in message and "(0, 1)" in message


def test_missing_file_and_column(tmp_path):
    with pytest.raises(SystemExit) as error:
        vc.main([str(tmp_path / "none.dat")])
    assert "no such file" in str(error.value.code)
    p = points()[:100]
    path = write_plane(tmp_path / "q.dat", p, np.ones(len(p)),
                       names=("u", "v", "omegaAlong"))
    with pytest.raises(SystemExit) as error:
        vc.main([path])
    assert "no column named vorticity" in str(error.value.code)


def test_one_sign_only(tmp_path, capsys):
    p = points()
    path = write_plane(tmp_path / "pos.dat", p, vorticity(
        p, [(u, v, GAMMA, RC) for u, v in POSITIVE]))
    out = tmp_path / "cores.dat"
    with pytest.raises(SystemExit) as error:
        vc.main([path, "--output", str(out)])
    assert "no core of negative sign" in str(error.value.code)
    assert "a_f" in str(error.value.code)
    # the cores are still printed and written
    assert "4 cores" in capsys.readouterr().out
    assert len(swimfoam.read_table(str(out))["u"]) == 4


def test_fewer_than_two_cores_per_sign(tmp_path):
    p = points()
    path = write_plane(tmp_path / "pair.dat", p, vorticity(
        p, [(0.6, A/2, GAMMA, RC), (0.8, -A/2, -GAMMA, RC)]))
    with pytest.raises(SystemExit) as error:
        vc.main([path])
    assert "L_f undefined: fewer than 2 cores" in str(error.value.code)
    cores = vc.find_cores(*np.loadtxt(path, unpack=True))
    values, _ = vc.spacings(cores)
    assert values["a_f"] == pytest.approx(A, rel=0.02)
    assert values["alternating"] == pytest.approx(0.2, rel=0.02)
    assert np.isnan(values["L_f"])


def test_plot(plane, tmp_path):
    out = tmp_path / "cores.png"
    vc.main([plane, "--plot", str(out)])
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
