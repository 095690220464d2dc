# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""The Python end of swimFoam's external controller (doc/control.md).

A case whose swimmer has the controller `externalAgent` asks an agent for
the gait at every decision: the solver sends the observation and waits for
the action on a ZeroMQ REQ/REP link, the agent's socket being the REP one.
Both are one flat JSON object of numbers and arrays of numbers (the format
of doc/control.md#messages):

observation (OBSERVATION_KEYS, SI units, lab frame)
    time, dt        [s] the time observed (the end of the last step) and
                    the time since the last decision (0 at the first)
    position        [m] the body's translation from its initial placement
    distance, speed [m], [m/s] along the swimming direction
    yaw             [rad] rotation about the kinematics' vertical axis
    yawRate         [rad/s] the angular velocity about that axis (0 unless
                    the body is sixDoF)
    force, moment   [N], [N m] the fluid's on the body (moment about the
                    origin)
    inputPower      [W] P_in = -int t.v_def dS over the body patches
    frequency, amplitude, bias, wavelength
                    the gait inputs applied ([Hz]; amplitude and
                    wavelength scales, 1 = the dictionary's; bias)
    and for every sensor <name> of the controller's 'sensors' (points in
    the body frame at the initial placement, moving rigidly with the body):
    x.<name>        [m] its present location
    p.<name>        [Pa] pressure (a kinematic one times rhoInf)
    U.<name>        [m/s] velocity
action (ACTION_KEYS), any subset; {} keeps the gait
    frequency, amplitude, bias, wavelength   the new gait targets
    reference       the agent's commanded value (written to control.dat)

    Environment     the case as a reinforcement-learning environment:
                    reset() starts the solver and returns the first
                    observation, step(action) returns (observation,
                    reward, done), done when the solver has ended
    PISpeedAgent    the reference agent: the in-solver speedPI controller
                    (piLoop) in Python, the same arithmetic in the same
                    order, so that the trajectory is the in-solver one
    serve           run an agent over a case to its end
"""

import json
import os
import subprocess
import time

import zmq

from .dictionary import Dictionary

CONTROLLER = "swimmerMotionCoeffs/controller"

#: The keys of every observation (sensors add x.<name>, p.<name>, U.<name>)
OBSERVATION_KEYS = ("time", "dt", "position", "distance", "speed", "yaw",
                    "yawRate",
                    "force", "moment", "inputPower", "frequency",
                    "amplitude", "bias", "wavelength")

#: The keys an action may have
ACTION_KEYS = ("frequency", "amplitude", "bias", "wavelength", "reference")


class AgentError(RuntimeError):
    pass


def sensors(observation):
    """The sensors of an observation: {name: (location, p, U)}, location and
    U as lists [x, y, z]."""
    return {key[2:]: (observation["x." + key[2:]], value,
                      observation["U." + key[2:]])
            for key, value in observation.items() if key.startswith("p.")}


def _action_text(action):
    """The action as JSON with every double exact (repr round trip)."""
    for key, value in action.items():
        if key not in ACTION_KEYS:
            raise AgentError("action key %r is not one of %s"
                             % (key, ", ".join(ACTION_KEYS)))
        if not isinstance(value, (int, float)):
            raise AgentError("action %s = %r is not a number" % (key, value))
    return json.dumps({k: float(v) for k, v in action.items()})


class Environment:
    """A swimFoam case driven by an agent: reset() and step(action).

    case        the case directory (prepared: mesh, 0/, the controller
                externalAgent in constant/dynamicMeshDict)
    command     the solver's command line (default: the case's
                application)
    reward      reward(observation, action) -> float; default: minus the
                squared difference of the speed from the action's
                "reference" (0 without one)
    log         the solver's log file in the case
    """

    def __init__(self, case, command=None, reward=None, log="log.solver"):
        self.case = os.path.abspath(case)
        mesh = Dictionary(os.path.join(self.case, "constant",
                                       "dynamicMeshDict"))
        self.address = mesh.value(CONTROLLER + "/address").strip('"')
        self.timeout = mesh.scalar(CONTROLLER + "/timeout", 60.0)
        if command is None:
            control = Dictionary(os.path.join(self.case, "system",
                                              "controlDict"))
            command = [control.word("application")]
        self.command = list(command)
        self.reward = reward or _speed_reward
        self.log = log
        self._context = zmq.Context.instance()
        self._socket = None
        self._solver = None
        self._logFile = None
        self.observation = None

    # The solver's end

    def _start(self):
        self._socket = self._context.socket(zmq.REP)
        self._socket.setsockopt(zmq.LINGER, 0)
        self._socket.bind(self.address)
        self._logFile = open(os.path.join(self.case, self.log), "w")
        self._solver = subprocess.Popen(self.command, cwd=self.case,
                                        stdout=self._logFile,
                                        stderr=subprocess.STDOUT)

    def _receive(self):
        """The next observation, or None once the solver has ended."""
        deadline = time.monotonic() + self.timeout
        while time.monotonic() < deadline:
            if self._socket.poll(100):
                text = self._socket.recv_string()
                return json.loads(text)
            if self._solver.poll() is not None:
                return None
        raise AgentError("no observation from the solver in %s within %g s"
                         % (self.case, self.timeout))

    # The agent's interface

    def reset(self):
        """Start the solver; the first observation."""
        self.close()
        self._start()
        self.observation = self._receive()
        if self.observation is None:
            raise AgentError("the solver ended before its first decision: "
                             "see %s" % os.path.join(self.case, self.log))
        return self.observation

    def step(self, action):
        """Send action; (observation, reward, done). At done the
        observation is the last one and the solver's exit status is in
        self.returncode."""
        self._socket.send_string(_action_text(action))
        obs = self._receive()
        done = obs is None
        if not done:
            self.observation = obs
        return self.observation, self.reward(self.observation, action), done

    @property
    def returncode(self):
        return None if self._solver is None else self._solver.poll()

    def close(self, kill=False):
        """Wait for the solver to end (or kill it) and close the link."""
        if self._solver is not None:
            if kill:
                self._solver.kill()
            self._solver.wait()
        if self._socket is not None:
            self._socket.close()
        if self._logFile is not None:
            self._logFile.close()
        self._socket = self._logFile = None


def _speed_reward(obs, action):
    if "reference" not in action:
        return 0.0
    return -(obs["speed"] - action["reference"])**2


class PISpeedAgent:
    """The speedPI controller of swimFoam in Python: the frequency (or the
    amplitude scale) from the speed error e = target(t) - U,

        u = clamp(u0 + kp e + I, lo, hi),  I += ki e dt  (unless u is held
                                                          at a limit by e)

    target is a callable of time [s] -> speed [m/s]."""

    def __init__(self, target, kp, ki, lo, hi, u0, input="frequency"):
        self.target, self.kp, self.ki = target, kp, ki
        self.lo, self.hi, self.u0 = lo, hi, u0
        self.input = input
        self.integral = 0.0

    def act(self, obs):
        reference = self.target(obs["time"])
        e = reference - obs["speed"]
        unclamped = self.u0 + self.kp*e + self.integral
        u = min(max(unclamped, self.lo), self.hi)
        windsUp = ((unclamped > self.hi and self.ki*e > 0)
                   or (unclamped < self.lo and self.ki*e < 0))
        if not windsUp:
            self.integral += self.ki*e*obs["dt"]
        return {self.input: u, "reference": reference}


def serve(env, agent, steps=None):
    """Run agent over env until the solver ends (or for steps decisions);
    the observations seen, and the solver's exit status."""
    seen = [env.reset()]
    done = False
    n = 0
    while not done and (steps is None or n < steps):
        obs, _, done = env.step(agent.act(seen[-1]))
        if not done:
            seen.append(obs)
        n += 1
    return seen, env.returncode
