#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Plot the cownose ray's speed and surge force: speed.png, and summarise.

Reads the swimmerMotion body history postProcessing/swimmerMotion/*/body.dat
(start times joined; position, speed and forces along the swimming
direction, -x: positive is head first) and plots against t/T the speed in
body lengths per second and the net, pressure and viscous surge forces.
Prints the speed at the end, the mean of every full fin beat, the force's
dominant frequency over the last full beat in fin-beat frequencies (the
book: thrust at twice the beat frequency), and U/V, V = f lambda, and
Re = U BL/nu at the end.

BL, f, lambda = chordLength/chordWaves come from constant/dynamicMeshDict,
nu from constant/transportProperties.

Usage:
    plotSpeed.py [--case DIR] [--output speed.png]
"""

import argparse
import os

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import swimfoam  # noqa: E402  (swimFoam's utilities/python, etc/bashrc)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--case", default=".")
    parser.add_argument("--output", default="speed.png")
    args = parser.parse_args()

    kinematics = swimfoam.Dictionary(
        os.path.join(args.case, "constant", "dynamicMeshDict"),
        "swimmerMotionCoeffs/kinematics")
    BL = kinematics.scalar("bodyLength")
    f = kinematics.scalar("frequency")
    wavelength = kinematics.scalar("chordLength")/kinematics.scalar("chordWaves")
    nu = swimfoam.scalar(
        os.path.join(args.case, "constant", "transportProperties"), "nu")
    T = 1/f

    try:
        h = swimfoam.body_history(args.case)
    except FileNotFoundError as error:
        raise SystemExit("plotSpeed.py: %s" % error)
    if h.rows() < 2:
        raise SystemExit("plotSpeed.py: the body history holds no data")
    t, u = h["time"], h["speed"]

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    a1.plot(t/T, u/BL, "k-", lw=1)
    a1.set_ylabel("U/BL [1/s]  (> 0 head first)")
    a1.set_title("cownoseRay: free-swimming speed and surge force from rest")
    a1.grid(True, lw=0.3)
    a2.plot(t/T, h["F"], "k-", lw=1, label="net")
    a2.plot(t/T, h["Fpressure"], "C0-", lw=0.8, label="pressure")
    a2.plot(t/T, h["Fviscous"], "C3-", lw=0.8, label="viscous")
    a2.axhline(0, color="0.6", lw=0.6)
    a2.set_xlabel("t/T")
    a2.set_ylabel("surge force [N]  (> 0 thrust)")
    a2.legend(loc="best", fontsize="small")
    a2.grid(True, lw=0.3)
    fig.tight_layout()
    out = os.path.join(args.case, args.output)
    fig.savefig(out, dpi=120)
    print("plotSpeed.py: wrote %s (%d steps, t = %g to %g s)"
          % (out, len(t), t[0], t[-1]))

    print("  at t = %.4g s: U = %.4g m/s = %.4f BL/s, travelled %.4g BL"
          % (t[-1], u[-1], u[-1]/BL, h["position"][-1]/BL))
    print("  U/V = %.4f (V = f lambda = %.4g m/s), Re = U BL/nu = %.3g"
          % (u[-1]/(f*wavelength), f*wavelength, abs(u[-1])*BL/nu))
    n = 0
    while (n + 1)*T <= t[-1] + 1e-9:
        m = (t >= n*T) & (t <= (n + 1)*T)
        if m.sum() > 2:
            tm, um, Fm = t[m], u[m], h["F"][m]
            print("  beat %d [%g, %g] s: mean U = %.4g m/s, mean F = %.4g N,"
                  " F from %.4g to %.4g N"
                  % (n + 1, n*T, (n + 1)*T, np.trapz(um, tm)/(tm[-1] - tm[0]),
                     np.trapz(Fm, tm)/(tm[-1] - tm[0]), Fm.min(), Fm.max()))
            # dominant frequency of the force over the beat (resampled)
            tr = np.linspace(tm[0], tm[-1], 256, endpoint=False)
            Fr = np.interp(tr, tm, Fm)
            spec = np.abs(np.fft.rfft(Fr - Fr.mean()))
            k = 1 + np.argmax(spec[1:])
            print("    dominant force frequency %.3g f" % (k/((tm[-1] - tm[0])*f)))
        n += 1


if __name__ == "__main__":
    main()
