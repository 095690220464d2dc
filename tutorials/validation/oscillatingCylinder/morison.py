#!/usr/bin/env python3
"""swimFoam validation case oscillatingCylinder: Morison fit of the in-line force.

Reads the forces function object's output (postProcessing/forces/*/force.dat,
force per metre of span with rho = 1), fits

    F(t) = -1/2 rho C_d D u|u| - rho C_i (pi D^2/4) du/dt,   u = dx/dt,

by least squares over the last NFIT periods, with the closed-form motion
x(t) = -A sin(omega t) of constant/dynamicMeshDict, and reports C_d, C_i, the
fit's residual and the first-harmonic amplitudes of the pressure and viscous
parts. With --table FILE it writes the measured-versus-published table
(referenceData.dat) as Markdown; with --check it exits with status 3 if a
coefficient deviates from its published value by more than the tolerance of
referenceData.dat.

    morison.py [--periods NFIT] [--plot forces.png] [--table validation.md] [--check]
"""
import argparse
import math
import os
import sys

import numpy as np

import swimfoam  # swimFoam's utilities/python (etc/bashrc)

D = 1.0         # cylinder diameter [m]
RHO = 1.0       # density of the force function object [kg/m^3]


def read_forces(case):
    """Time, (total, pressure, viscous) x-force of forces/<time>/force.dat,
    the segments of a restarted run joined."""
    try:
        forces = swimfoam.read_series(case, "forces", "force.dat")
    except FileNotFoundError as error:
        sys.exit("morison.py: %s" % error)
    return np.column_stack([forces["Time"], forces["total_x"],
                            forces["pressure_x"], forces["viscous_x"]])


def harmonic(t, f, omega):
    """Amplitude and phase (f ~ amp sin(omega t + phase)) of the first harmonic."""
    s = np.trapz(f*np.sin(omega*t), t)
    c = np.trapz(f*np.cos(omega*t), t)
    span = t[-1] - t[0]
    return 2*math.hypot(s, c)/span, math.degrees(math.atan2(c, s))


def read_reference(path):
    ref = {}
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        name, value, tol = line.split()[:3]
        ref[name] = (float(value), None if tol == "none" else float(tol))
    return ref


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default=".")
    ap.add_argument("--periods", type=int, default=2, help="periods fitted (last N)")
    ap.add_argument("--plot", help="PNG of the force history and fit")
    ap.add_argument("--table", help="write the Markdown validation table here")
    ap.add_argument("--check", action="store_true",
                    help="exit 3 if a deviation exceeds its tolerance")
    args = ap.parse_args()

    dmd = os.path.join(args.case, "constant/dynamicMeshDict")
    kinematics = swimfoam.Dictionary(dmd, "swimmerMotionCoeffs/kinematics")
    f = kinematics.scalar("frequency")
    A = kinematics.scalar("heaveAmplitude")
    nu = swimfoam.scalar(os.path.join(args.case, "constant/transportProperties"), "nu")
    omega = 2*math.pi*f
    T = 1/f
    Umax = A*omega
    Re, KC = Umax*D/nu, Umax/(f*D)

    data = read_forces(args.case)
    t, Fx, Fp, Fv = data.T
    nPeriods = int(math.floor(t[-1]/T + 1e-6))
    if nPeriods < args.periods + 1:
        sys.exit("morison.py: %d complete periods, %d needed (the first is the "
                 "start-up)" % (nPeriods, args.periods + 1))
    t0, t1 = (nPeriods - args.periods)*T, nPeriods*T
    w = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)

    # Resample the (adaptive-step) history onto a uniform grid over the fit
    # window, so that every phase of the cycle has the same weight
    tu = np.linspace(t0, t1, 200*args.periods + 1)
    F = np.interp(tu, t[w], Fx[w])
    u = -Umax*np.cos(omega*tu)
    dudt = Umax*omega*np.sin(omega*tu)
    M = np.column_stack((-0.5*RHO*D*u*np.abs(u), -RHO*math.pi*D**2/4*dudt))
    (Cd, Ci), *_ = np.linalg.lstsq(M, F, rcond=None)
    Ffit = M @ np.array([Cd, Ci])
    resid = np.sqrt(np.mean((F - Ffit)**2))/np.sqrt(np.mean(F**2))

    ampP, phP = harmonic(tu, np.interp(tu, t[w], Fp[w]), omega)
    ampV, phV = harmonic(tu, np.interp(tu, t[w], Fv[w]), omega)
    ampT, phT = harmonic(tu, F, omega)
    q = 0.5*RHO*Umax**2*D     # force scale of the coefficients

    # Attached-flow (Stokes-Wang) closed form at beta = Re/KC
    pb = math.pi*Re/KC
    CdSW = 1.5*math.pi**3/KC*(pb**-0.5 + pb**-1 - 0.25*pb**-1.5)
    CiSW = 1 + 4*pb**-0.5 + pb**-1.5

    print("oscillatingCylinder: Re = %.4g, KC = %.4g, T = %.4g s, %d periods run, "
          "fit over t = %.4g to %.4g s (%d samples)"
          % (Re, KC, T, nPeriods, t0, t1, w.sum()))
    print("Morison fit: C_d = %.4f, C_i = %.4f, rms residual %.1f %% of the rms force"
          % (Cd, Ci, 100*resid))
    print("first harmonic of the in-line force / (rho U_max^2 D/2): total %.3f, "
          "pressure %.3f, viscous %.3f" % (ampT/q, ampP/q, ampV/q))
    print("Stokes-Wang attached-flow theory: C_d = %.3f, C_i = %.3f" % (CdSW, CiSW))

    ref = read_reference(os.path.join(here, "referenceData.dat"))
    rows = []   # quantity, measured, published, deviation, ok
    failed = False
    for name, value in (("C_d", Cd), ("C_i", Ci)):
        pub, tol = ref[name]
        dev = (value - pub)/pub
        ok = tol is None or abs(dev) <= tol
        failed |= not ok
        rows.append(("%s (Morison fit, Duetsch et al. 1998)" % name, "%.3f" % value,
                     "%.2f" % pub, "%+.1f %%%s" % (100*dev, "" if ok else " FAIL")))
    rows.append(("C_d, attached-flow theory (Stokes-Wang)", "%.3f" % Cd, "%.3f" % CdSW,
                 "%+.1f %% (reported only)" % (100*(Cd - CdSW)/CdSW)))
    rows.append(("C_i, attached-flow theory (Stokes-Wang)", "%.3f" % Ci, "%.3f" % CiSW,
                 "%+.1f %% (reported only)" % (100*(Ci - CiSW)/CiSW)))
    rows.append(("pressure-force amplitude / (rho U_max^2 D/2)", "%.3f" % (ampP/q), "-", "-"))
    rows.append(("viscous-force amplitude / (rho U_max^2 D/2)", "%.3f" % (ampV/q), "-", "-"))
    rows.append(("rms residual of the Morison fit", "%.1f %%" % (100*resid), "-", "-"))

    widths = [max(len(r[i]) for r in rows + [("quantity", "measured", "published",
                                              "deviation")]) for i in range(4)]
    fmt = "  ".join("%%-%ds" % wd for wd in widths)
    print()
    print(fmt % ("quantity", "measured", "published", "deviation"))
    for r in rows:
        print(fmt % r)

    if args.table:
        with open(args.table, "w") as out:
            out.write("## oscillatingCylinder (Re = %.4g, KC = %.4g)\n\n" % (Re, KC))
            out.write("Morison fit over t = %.4g to %.4g s (the last %d of %d periods); "
                      "tolerance %s relative on C_d and C_i.\n\n"
                      % (t0, t1, args.periods, nPeriods,
                         ", ".join("%s %g" % (k, v[1]) for k, v in ref.items()
                                   if v[1] is not None)))
            out.write("| quantity | measured | published | deviation |\n")
            out.write("|---|---|---|---|\n")
            for r in rows:
                out.write("| %s |\n" % " | ".join(r))
            out.write("\n%s\n" % ("FAILED: a deviation exceeds its tolerance" if failed
                                  else "All deviations within tolerance."))

    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4.5))
        keep = t > 0.05*T      # skip the impulsive-start spike
        ax.plot(t[keep]/T, Fx[keep]/q, "k-", lw=1.2, label="total")
        ax.plot(t[keep]/T, Fp[keep]/q, "b-", lw=0.8, label="pressure")
        ax.plot(t[keep]/T, Fv[keep]/q, "g-", lw=0.8, label="viscous")
        ax.plot(tu/T, Ffit/q, "r--", lw=1.2,
                label="Morison fit: C_d = %.2f, C_i = %.2f" % (Cd, Ci))
        tt = np.linspace(t0, t1, 400)
        uu, aa = -Umax*np.cos(omega*tt), Umax*omega*np.sin(omega*tt)
        Fref = -0.5*RHO*ref["C_d"][0]*D*uu*np.abs(uu) - RHO*ref["C_i"][0]*math.pi*D**2/4*aa
        ax.plot(tt/T, Fref/q, ":", color="orange", lw=1.5,
                label="Morison with Duetsch et al.'s C_d = %.2f, C_i = %.2f"
                % (ref["C_d"][0], ref["C_i"][0]))
        ax.set_xlabel("t/T")
        ax.set_ylabel(r"$F_x / (\rho U_{max}^2 D/2)$")
        ax.set_title("Oscillating cylinder, Re = %.0f, KC = %.0f" % (Re, KC))
        ax.set_ylim(-6, 6)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print("wrote", args.plot)

    if args.check and failed:
        sys.exit(3)


if __name__ == "__main__":
    main()
