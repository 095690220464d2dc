#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Cycle-mean thrust of tethered ribbon-fin runs, and the thrust law fit.

For every case directory given, reads constant/caseSettings (frequency f,
finWaves Lf/lambda, inletSpeed U) and the body history of the swimmerMotion
motion solver, postProcessing/swimmerMotion/*/body.dat (restarted segments
joined): the fluid force on the fin along the swimming direction -x, so
thrust > 0. The thrust T of a case is the mean of that force over its last
--average full periods (default 1); also its pressure and viscous parts and
the change of the period mean over the last period. The hull's force, from
the forces function object postProcessing/forcesHull/*/force.dat, gives the
hull's drag D (its force along +x, so the hull pushes back with -D) and the
net force of the held robot along -x, N = T - D, what a load cell measures.

With several cases, per (f, Lf/lambda) with at least one case, the fit of

    T = 1/2 Cx rho Ae (V - U)|V - U|,   Ae = 2 Lf Hf sin(thetaMax),  V = f lambda

by least squares in the fin's thrust T (Cx = sum(T g)/sum(g^2),
g = 1/2 rho Ae (V-U)|V-U|); the net force N is reported beside it,
and the log-log slope of T against V - U over the cases with V > U and
T > 0 (2 for the law; needs two such cases).

Usage:
    ribbonFinThrust.py CASE [CASE ...] [--average N] [--plot thrust.png]
                       [--table sweep.dat] [--markdown summary.md]
                       [--fit fit.dat]
"""

import argparse
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import swimfoam  # noqa: E402  (swimFoam's utilities/python, etc/bashrc)

RHO = 1000.0            # water [kg/m^3], the motion solver's rhoInf
FIN_LENGTH = 0.30       # Lf [m]
FIN_HEIGHT = 0.077      # Hf [m]
THETA_MAX = 30.0        # [deg]
SWEPT_AREA = 2*FIN_LENGTH*FIN_HEIGHT*math.sin(math.radians(THETA_MAX))


def read_history(case):
    """The body history rows (dicts), every start time's segment joined."""
    if not swimfoam.segments(case, "swimmerMotion", "body.dat"):
        return []
    return swimfoam.body_history(case).records()


def read_patch_force(case, name):
    """Rows of (time, force along -x, its pressure and viscous parts) from
    the forces function object 'name', segments joined."""
    if not swimfoam.segments(case, name, "force.dat"):
        return []
    forces = swimfoam.read_series(case, name, "force.dat")
    return [{"time": t, "F": -f, "Fpressure": -p, "Fviscous": -v}
            for t, f, p, v in zip(forces["Time"], forces["total_x"],
                                  forces["pressure_x"], forces["viscous_x"])]


def mean_over(rows, key, t0, t1):
    """Time average (trapezoidal) of the samples in [t0, t1]."""
    pairs = [(r["time"], r[key]) for r in rows
             if t0 - 1e-9 <= r["time"] <= t1 + 1e-9]
    if len(pairs) < 2:
        return float("nan")
    area = sum(0.5*(a[1] + b[1])*(b[0] - a[0])
               for a, b in zip(pairs[:-1], pairs[1:]))
    return area/(pairs[-1][0] - pairs[0][0])


def analyse(case, average):
    settings = os.path.join(case, "constant", "caseSettings")
    f = swimfoam.scalar(settings, "frequency")
    waves = swimfoam.scalar(settings, "finWaves")
    u = swimfoam.scalar(settings, "inletSpeed")
    period = 1/f
    rows = read_history(case)
    nan = float("nan")
    r = {"case": os.path.basename(os.path.abspath(case)), "f": f,
         "waves": waves, "U": u, "V": f*FIN_LENGTH/waves, "rows": rows,
         "periods": 0, "T": nan, "Tp": nan, "Tv": nan, "change": nan,
         "periodMeans": [], "D": nan, "Dp": nan, "Dv": nan, "N": nan,
         "hullRows": read_patch_force(case, "forcesHull"),
         "netMeans": []}
    if not rows:
        return r
    n = int(math.floor(rows[-1]["time"]/period + 1e-6))
    r["periods"] = n
    r["periodMeans"] = [mean_over(rows, "F", k*period, (k + 1)*period)
                        for k in range(n)]
    if n >= average:
        t0, t1 = (n - average)*period, n*period
        r["T"] = mean_over(rows, "F", t0, t1)
        r["Tp"] = mean_over(rows, "Fpressure", t0, t1)
        r["Tv"] = mean_over(rows, "Fviscous", t0, t1)
        hull = r["hullRows"]
        if hull:
            # drag: the hull's force along +x
            r["D"] = -mean_over(hull, "F", t0, t1)
            r["Dp"] = -mean_over(hull, "Fpressure", t0, t1)
            r["Dv"] = -mean_over(hull, "Fviscous", t0, t1)
            r["N"] = r["T"] - r["D"]
    if r["hullRows"]:
        r["netMeans"] = [t + mean_over(r["hullRows"], "F", k*period,
                                       (k + 1)*period)
                         for k, t in enumerate(r["periodMeans"])]
    if n >= 2 and r["periodMeans"][-1] != 0:
        r["change"] = r["periodMeans"][-1] - r["periodMeans"][-2]
    return r


def law(v_minus_u):
    """g = 1/2 rho Ae (V - U)|V - U|: T = Cx g."""
    return 0.5*RHO*SWEPT_AREA*v_minus_u*abs(v_minus_u)


def fit(group):
    """Cx and the log-log slope of a group of cases (same f, Lf/lambda)."""
    pts = [(c["V"] - c["U"], c["T"]) for c in group if c["T"] == c["T"]]
    g2 = sum(law(d)**2 for d, _ in pts)
    cx = sum(t*law(d) for d, t in pts)/g2 if g2 > 0 else float("nan")
    logs = [(math.log(d), math.log(t)) for d, t in pts if d > 0 and t > 0]
    slope = float("nan")
    if len(logs) >= 2:
        mx = sum(x for x, _ in logs)/len(logs)
        my = sum(y for _, y in logs)/len(logs)
        sxx = sum((x - mx)**2 for x, _ in logs)
        if sxx > 0:
            slope = sum((x - mx)*(y - my) for x, y in logs)/sxx
    return cx, slope, len(pts), len(logs)


def fmt(v, spec):
    return "nan" if v != v else spec % v


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("cases", nargs="+")
    parser.add_argument("--average", type=int, default=1,
                        help="periods at the end to average (default 1)")
    parser.add_argument("--plot", help="image: force history (one case) or"
                        " thrust against V - U with the fitted law")
    parser.add_argument("--table", help="whitespace table of the cases")
    parser.add_argument("--markdown", help="markdown table of cases and fits")
    parser.add_argument("--fit", help="whitespace table of the fits")
    args = parser.parse_args()

    cases = sorted((analyse(c, args.average) for c in args.cases),
                   key=lambda c: (c["f"], c["waves"], c["U"]))
    for c in cases:
        print("%s: f = %g Hz, Lf/lambda = %g, U = %g m/s, V = %.4g m/s,"
              " %d periods" % (c["case"], c["f"], c["waves"], c["U"], c["V"],
                               c["periods"]))
        print("  period means of the thrust [N]: " + " ".join(
            "%.5f" % t for t in c["periodMeans"]))
        print("  thrust over the last %d periods T = %s N (pressure %s,"
              " viscous %s); last change %s N"
              % (args.average, fmt(c["T"], "%.5g"), fmt(c["Tp"], "%.5g"),
                 fmt(c["Tv"], "%.5g"), fmt(c["change"], "%+.3g")))
        print("  hull drag D = %s N (pressure %s, viscous %s); net force of"
              " the held robot along -x N = T - D = %s N"
              % (fmt(c["D"], "%.5g"), fmt(c["Dp"], "%.5g"),
                 fmt(c["Dv"], "%.5g"), fmt(c["N"], "%.5g")))
        if c["netMeans"]:
            print("  period means of the net force [N]: " + " ".join(
                "%.5f" % t for t in c["netMeans"]))

    groups = {}
    for c in cases:
        groups.setdefault((c["f"], c["waves"]), []).append(c)
    fits = {}
    for key, group in sorted(groups.items()):
        cx, slope, n, nlog = fit(group)
        fits[key] = (cx, slope, n, nlog)
        if len(cases) > 1:
            print("f = %g Hz, Lf/lambda = %g: Cx = %s from %d cases; log-log"
                  " slope %s from %d cases with V > U, T > 0"
                  % (key[0], key[1], fmt(cx, "%.4g"), n,
                     fmt(slope, "%.3f"), nlog))

    if args.table:
        with open(args.table, "w") as out:
            out.write("# ribbonFin tethered sweep (ribbonFinThrust.py): f [Hz],"
                      " Lf/lambda, U [m/s], V = f lambda [m/s], V - U [m/s],\n"
                      "# T thrust (mean over the last %d periods) [N], its"
                      " pressure and viscous parts Tp Tv [N], change of the\n"
                      "# period mean over the last period [N], periods run;"
                      " the hull's drag D and its pressure and viscous\n"
                      "# parts Dp Dv [N], the net force N = T - D [N];"
                      " Ae = %.6g m^2, rho = %g kg/m^3\n"
                      % (args.average, SWEPT_AREA, RHO))
            out.write("# f Lf/lambda U V V-U T Tp Tv change periods"
                      " D Dp Dv N\n")
            for c in cases:
                out.write("%g %g %g %.6g %.6g %s %s %s %s %d %s %s %s %s\n" % (
                    c["f"], c["waves"], c["U"], c["V"], c["V"] - c["U"],
                    fmt(c["T"], "%.6g"), fmt(c["Tp"], "%.6g"),
                    fmt(c["Tv"], "%.6g"), fmt(c["change"], "%.3g"),
                    c["periods"], fmt(c["D"], "%.6g"), fmt(c["Dp"], "%.6g"),
                    fmt(c["Dv"], "%.6g"), fmt(c["N"], "%.6g")))
        print("wrote %s" % args.table)
    if args.fit:
        with open(args.fit, "w") as out:
            out.write("# ribbonFin thrust law T = 1/2 Cx rho Ae (V-U)|V-U|"
                      " fitted per (f, Lf/lambda): f Lf/lambda Cx slope"
                      " nCases nLogCases\n")
            for (f, w), (cx, slope, n, nlog) in sorted(fits.items()):
                out.write("%g %g %s %s %d %d\n" % (f, w, fmt(cx, "%.6g"),
                                                   fmt(slope, "%.6g"), n,
                                                   nlog))
        print("wrote %s" % args.fit)
    if args.markdown:
        with open(args.markdown, "w") as out:
            out.write("| f [Hz] | Lf/λ | U [m/s] | V [m/s] | V − U [m/s] |"
                      " T fin [N] | T_p [N] | T_v [N] | last change [N] |"
                      " periods | D hull [N] | N = T − D [N] |\n|"
                      + "---|"*12 + "\n")
            for c in cases:
                out.write("| %g | %g | %g | %.4g | %.4g | %s | %s | %s | %s"
                          " | %d | %s | %s |\n" % (
                              c["f"], c["waves"], c["U"], c["V"],
                              c["V"] - c["U"], fmt(c["T"], "%.4g"),
                              fmt(c["Tp"], "%.4g"), fmt(c["Tv"], "%.4g"),
                              fmt(c["change"], "%+.2g"), c["periods"],
                              fmt(c["D"], "%.4g"), fmt(c["N"], "%.4g")))
            out.write("\n| f [Hz] | Lf/λ | C_x | log-log slope | cases |\n"
                      "|---|---|---|---|---|\n")
            for (f, w), (cx, slope, n, nlog) in sorted(fits.items()):
                out.write("| %g | %g | %s | %s | %d (%d with V > U, T > 0)"
                          " |\n" % (f, w, fmt(cx, "%.3f"),
                                    fmt(slope, "%.2f"), n, nlog))
        print("wrote %s" % args.markdown)
    if args.plot:
        fig, ax = plt.subplots(figsize=(7, 4.2))
        if len(cases) == 1:
            c = cases[0]
            ax.plot([r["time"]*c["f"] for r in c["rows"]],
                    [r["F"] for r in c["rows"]], "k-", lw=0.8,
                    label="fin: force along -x (thrust)")
            for k, t in enumerate(c["periodMeans"]):
                ax.plot([k, k + 1], [t, t], "C3-", lw=2,
                        label="fin: period mean" if k == 0 else None)
            hull = c["hullRows"]
            if hull:
                ax.plot([r["time"]*c["f"] for r in hull],
                        [r["F"] for r in hull], "C0-", lw=0.8,
                        label="hull: force along -x (−drag)")
                for k, t in enumerate(c["netMeans"]):
                    ax.plot([k, k + 1], [t, t], "C2-", lw=2,
                            label="net (fin + hull): period mean"
                            if k == 0 else None)
                # the impulsive start (uniform flow on a no-slip hull)
                # gives a spike in the first steps: left off the scale
                late = [r["F"] for rr in (c["rows"], hull) for r in rr
                        if r["time"]*c["f"] >= 0.1]
                lo, hi = min(late + [0]), max(late)
                ax.set_ylim(lo - 0.1*(hi - lo), hi + 0.1*(hi - lo))
            ax.set_xlabel("t f")
            ax.set_ylabel("force along −x [N]")
            ax.set_title("ribbonFin tethered: f = %g Hz, Lf/λ = %g, U = %g m/s"
                         % (c["f"], c["waves"], c["U"]))
        else:
            for k, ((f, w), group) in enumerate(sorted(groups.items())):
                d = [c["V"] - c["U"] for c in group]
                ax.plot(d, [c["T"] for c in group], "o", color="C%d" % k,
                        label="CFD f = %g Hz, Lf/λ = %g" % (f, w))
                cx = fits[(f, w)][0]
                if cx == cx:
                    lo, hi = min(d + [0]), max(d)
                    xs = [lo + (hi - lo)*i/100 for i in range(101)]
                    ax.plot(xs, [cx*law(x) for x in xs], "-", color="C%d" % k,
                            lw=1, label="law, fitted Cx = %.3f" % cx)
                n = [c["N"] for c in group]
                if any(v == v for v in n):
                    ax.plot(d, n, "s", mfc="none", color="C%d" % k,
                            label="open squares: net force N = T − D"
                            " (fin + hull)" if k == 0 else None)
            ax.axhline(0, color="0.6", lw=0.6)
            ax.axvline(0, color="0.6", lw=0.6)
            ax.set_xlabel("V − U [m/s]")
            ax.set_ylabel("cycle-mean fin thrust T [N]")
            ax.set_title("ribbonFin tethered: T = ½ Cx ρ Ae (V−U)|V−U|")
        ax.legend(fontsize="small")
        ax.grid(True, lw=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        print("wrote %s" % args.plot)


if __name__ == "__main__":
    main()
