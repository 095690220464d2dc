# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""swimfoam.cycles.trailing_means and the reference agent of
swimfoam.control (its run through ZeroMQ against the solver is
tests/cases/test_speedControl.sh)."""

import math

import numpy as np
import pytest

import swimfoam


def test_trailing_means_exact():
    t = np.linspace(0, 4, 4001)
    # a linear signal: the mean over [t - w, t] is its value at t - w/2
    m = swimfoam.trailing_means(t, 3*t + 1, 0.5)
    late = t >= 0.5
    assert np.allclose(m[late], 3*(t[late] - 0.25) + 1, rtol=0, atol=1e-12)
    assert np.isnan(m[~late]).all()
    # a sine over its own (varying) period: 0 up to the trapezoid's error
    f = 1 + 0.0*t
    m = swimfoam.trailing_means(t, np.sin(2*math.pi*t), 1/f)
    assert np.nanmax(np.abs(m)) < 1e-5


def test_pi_speed_agent_law():
    pytest.importorskip("zmq")
    from swimfoam.control import PISpeedAgent
    agent = PISpeedAgent(lambda t: 0.5, kp=2, ki=4, lo=0.5, hi=1.5, u0=1)
    # u = 1 + 2*0.1, the integral starts at the first dt
    a = agent.act({"time": 0, "speed": 0.4, "dt": 0})
    assert a == {"frequency": 1.2, "reference": 0.5}
    assert agent.integral == 0
    agent.act({"time": 0.1, "speed": 0.4, "dt": 0.1})
    assert agent.integral == pytest.approx(0.04, abs=1e-15)
    # saturated above: the integral holds while the error pushes further
    held = agent.integral
    assert agent.act({"time": 0.2, "speed": 0.0, "dt": 0.1})["frequency"] == 1.5
    assert agent.integral == held


def test_sensors_and_action_keys():
    pytest.importorskip("zmq")
    from swimfoam.control import AgentError, _action_text, sensors
    obs = {"time": 1.0, "x.head": [0.1, 0, 0], "p.head": -0.25,
           "U.head": [0.3, 0.01, 0], "x.tail": [1.1, 0, 0], "p.tail": 0.5,
           "U.tail": [0, 0, 0]}
    assert sensors(obs) == {"head": ([0.1, 0, 0], -0.25, [0.3, 0.01, 0]),
                            "tail": ([1.1, 0, 0], 0.5, [0, 0, 0])}
    assert _action_text({"wavelength": 1.1}) == '{"wavelength": 1.1}'
    with pytest.raises(AgentError, match="not one of"):
        _action_text({"wavelenght": 1.1})


def test_step_response_closed_forms():
    # a first-order step 1 - exp(-t): inside 2 % from t = ln 50 on, no
    # overshoot, the error at the end exp(-t)
    t = np.linspace(0, 10, 100001)
    y = 1 - np.exp(-t)
    r = swimfoam.step_response(t, y, 1.0, before=0.0, band=0.02, tail=0.5)
    assert r["settling"] == pytest.approx(math.log(50), abs=1e-4)
    assert r["overshoot"] == 0
    assert r["error"] == pytest.approx(-np.mean(np.exp(-t[t >= 9.5])), rel=1e-12)
    # a second-order step, damping z: the overshoot exp(-pi z/sqrt(1 - z^2))
    z, w = 0.3, 2.0
    wd = w*math.sqrt(1 - z*z)
    y = 1 - np.exp(-z*w*t)*(np.cos(wd*t) + z/math.sqrt(1 - z*z)*np.sin(wd*t))
    assert swimfoam.overshoot(y, 1.0, 0.0) == pytest.approx(
        math.exp(-math.pi*z/math.sqrt(1 - z*z)), abs=1e-8)
    # a step down: the undershoot below the command, from above
    assert swimfoam.overshoot(2 - y, 1.0, 2.0) == pytest.approx(
        math.exp(-math.pi*z/math.sqrt(1 - z*z)), abs=1e-8)
    # not settled at the end: nan
    assert math.isnan(swimfoam.settling_time(t, np.sin(t), 0.0, 0.1))


def test_command_segments():
    ref = np.array([0, 0, 0, 5, 5, 5, 5, 2, 2, 2], dtype=float)
    assert swimfoam.command_segments(ref) == [(0, 3), (3, 7), (7, 10)]
