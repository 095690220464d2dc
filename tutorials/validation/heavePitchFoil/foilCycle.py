#!/usr/bin/env python3
"""swimFoam validation case heavePitchFoil: the last cycle's thrust and efficiency.

Reads the swimmingPerformance function object's output
(postProcessing/swimPerf/*/cycles.dat and swimmingPerformance.dat) and prints,
for the last complete period, in the oscillating-foil literature's terms
(Anderson et al. 1998, Read et al. 2003):

    C_T = <F>/(rho U^2 c s/2)      <F> the cycle-mean net force along the
                                   swimming direction (thrust > 0)
    C_P = <P_in>/(rho U^3 c s/2)   P_in the power the foil puts into the
                                   fluid (heave and pitch)
    eta = <F> U/<P_in>

St = 2 f h0/U is the kinematic Strouhal number of constant/dynamicMeshDict.
Appends "St C_T C_P eta" to --append FILE (Allvalidate's sweep) and draws the
force and power history with --plot FILE.
"""
import argparse
import os
import sys

import swimfoam  # swimFoam's utilities/python (etc/bashrc)


def read_series(case, filename):
    """Columns by name of postProcessing/swimPerf/<time>/filename, the
    segments of a restarted run joined."""
    try:
        return swimfoam.read_series(case, "swimPerf", filename)
    except FileNotFoundError as error:
        sys.exit("foilCycle.py: %s" % error)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default=".")
    ap.add_argument("--plot")
    ap.add_argument("--append")
    args = ap.parse_args()

    kinematics = swimfoam.Dictionary(
        os.path.join(args.case, "constant/dynamicMeshDict"),
        "swimmerMotionCoeffs/kinematics")
    f = kinematics.scalar("frequency")
    h0 = kinematics.scalar("heaveAmplitude")
    theta0 = kinematics.scalar("pitchAmplitude")
    perf = swimfoam.Dictionary(os.path.join(args.case, "system/controlDict"),
                               "functions/swimPerf")
    U = perf.scalar("freeStreamSpeed")
    area = perf.scalar("coefficients/area")
    rho = perf.scalar("rhoInf")
    St = 2*f*h0/U
    q = 0.5*rho*U**2*area

    cyc = read_series(args.case, "cycles.dat").records()
    if not cyc:
        sys.exit("foilCycle.py: no complete cycle in cycles.dat")
    last = cyc[-1]
    F, Pin = last["F"], last["Pin"]
    CT, CP = F/q, Pin/(q*U)
    eta = F*U/Pin if Pin > 0 else float("nan")
    print("heavePitchFoil: St = %.3f (f = %.5g Hz, h0 = %.3g c, theta0 = %.2f deg), "
          "%d complete cycles; the last, [%.4g, %.4g] s:"
          % (St, f, h0, theta0, len(cyc), last["tStart"], last["tEnd"]))
    print("    <F> = %.5g N (pressure %.5g, viscous %.5g), <P_in> = %.5g W"
          % (F, last["Fp"], last["Fv"], Pin))
    print("    C_T = %.4f, C_P = %.4f, eta = %.4f, trailing-edge St = %.3f"
          % (CT, CP, eta, last["St"]))
    if len(cyc) > 1:
        prev = cyc[-2]
        print("    previous cycle: C_T = %.4f, eta = %.4f"
              % (prev["F"]/q, prev["F"]*U/prev["Pin"]))
    if args.append:
        with open(args.append, "a") as out:
            out.write("%.4f %.6f %.6f %.6f\n" % (St, CT, CP, eta))

    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        sig = read_series(args.case, "swimmingPerformance.dat")
        t = sig["time"]*f
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        a1.plot(t, sig["F"]/q, "k-", lw=1, label="net force (thrust > 0)")
        a1.plot(t, sig["Fp"]/q, "b-", lw=0.7, label="pressure")
        a1.plot(t, sig["Fv"]/q, "g-", lw=0.7, label="viscous")
        a1.axhline(CT, color="r", ls="--", lw=1, label="last-cycle mean C_T = %.3f" % CT)
        a1.set_ylabel(r"$F/(\rho U^2 c s/2)$")
        a1.set_ylim(-3, 6)
        a1.legend(fontsize=8, loc="upper left")
        a1.grid(alpha=0.3)
        a1.set_title("heaving and pitching NACA 0012, St = %.2f, h0/c = %.2f, "
                     r"$\theta_0$ = %.1f$^\circ$" % (St, h0, theta0))
        a2.plot(t, sig["Pin"]/(q*U), "k-", lw=1, label="input power")
        a2.axhline(CP, color="r", ls="--", lw=1,
                   label=r"last-cycle mean C_P = %.3f, $\eta$ = %.2f" % (CP, eta))
        a2.set_ylabel(r"$P_{in}/(\rho U^3 c s/2)$")
        a2.set_xlabel("t/T")
        a2.set_ylim(-5, 15)
        a2.legend(fontsize=8, loc="upper left")
        a2.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print("wrote", args.plot)


if __name__ == "__main__":
    main()
