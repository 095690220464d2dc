#!/usr/bin/env python3
# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Summarise robotFishCounterflow runs: steady speed, acceleration time,
Froude efficiency and force coefficients per frequency and environment.

For every case directory given, reads
  constant/caseSettings                    frequency f, inlet speed Uc
  constant/dynamicMeshDict                 body length BL
  postProcessing/swimPerf/*/cycles.dat     swimmingPerformance, per period
  postProcessing/swimmerMotion/*/body.dat  the body history, per step
(restarted segments joined, a later segment overriding the earlier rows).

Per case, from the last complete period (the "steady" values):
  U        cycle-mean ground speed (the body's surge velocity) [m/s]
  Uw       speed through the water, U + Uc (Uc the counterflow) [m/s]
  t90      acceleration time: the first time the speed reaches 90 % of U
  tacc1    the first period end from which every cycle-mean speed lies
           within 1 % of U (swimmingPerformance's acceleration time)
           (both nan while the last period is not steady)
  etaF     Froude efficiency <T>U/(<T>U + <Plat>) (swimmingPerformance,
           ground speed); etaFw the same with Uw
  CT, CD, CF  cycle-mean thrust, drag, net force over 1/2 rho U^2 S
           (swimmingPerformance's coefficients at the ground speed); CTw with Uw
  St       f App/Uw, App the tail's peak-to-peak excursion
  Re       Uw BL/nu
  steady   1 if the last period's mean changed by < 1 % (swimmingPerformance)

Usage:
    robotFishResults.py CASE [CASE ...] [--plot speed.png]
                        [--table sweep.dat] [--markdown summary.md]
"""

import argparse
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import swimfoam  # noqa: E402  (swimFoam's utilities/python, etc/bashrc)


def joined(case, name, filename):
    """The rows (dicts) of a postProcessing file joined over the restart
    segments; [] if the case has none."""
    if not swimfoam.segments(case, name, filename):
        return []
    return swimfoam.read_series(case, name, filename).records()


def analyse(case):
    """The summary of one case as a dict."""
    settings = os.path.join(case, "constant", "caseSettings")
    f = swimfoam.scalar(settings, "frequency")
    uc = swimfoam.scalar(settings, "inflowSpeed")
    bl = swimfoam.scalar(os.path.join(case, "constant", "dynamicMeshDict"),
                         "swimmerMotionCoeffs/kinematics/length")
    body = joined(case, "swimmerMotion", "body.dat")
    cycles = joined(case, "swimPerf", "cycles.dat")
    if not body:
        raise SystemExit("robotFishResults.py: no body history in %s" % case)
    result = {"case": os.path.basename(os.path.abspath(case)), "f": f,
              "Uc": uc, "env": "counterflow" if uc > 0 else "still",
              "BL": bl, "cycles": len(cycles), "tEnd": body[-1]["time"],
              "x": body[-1]["position"], "body": body, "cycleRows": cycles}
    nan = float("nan")
    for k in ("U", "Uw", "t90", "tacc1", "etaF", "etaFw", "CT", "CD", "CF",
              "CTw", "St", "Re", "steady", "Ures", "T", "D", "change"):
        result[k] = nan
    if not cycles:
        return result
    last = cycles[-1]
    u = last["U"]
    uw = u + uc
    result.update(U=u, Uw=uw, etaF=last["etaFroude"], CT=last["CT"],
                  CD=last["CD"], CF=last["CF"], steady=last["steady"],
                  Ures=last["Uresidual"], T=last["T"], D=last["D"])
    # Coefficients through the water: same reference area, q at Uw
    if last["CT"] == last["CT"] and u != 0:
        result["CTw"] = last["CT"]*(u/uw)**2
    tu = last["T"]*uw
    if tu + last["Plat"] != 0:
        result["etaFw"] = tu/(tu + last["Plat"])
    if uw > 0:
        result["St"] = f*last["App"]/uw
        result["Re"] = last["Re"]*uw/u if u != 0 else nan
    if len(cycles) > 1 and u != 0:
        result["change"] = (u - cycles[-2]["U"])/u
    # Acceleration times: only once the last period is steady (before, the
    # "final" speed is still rising and they would mean nothing)
    if last["steady"] != 1:
        return result
    for r in body:
        if u > 0 and r["speed"] >= 0.9*u:
            result["t90"] = r["time"]
            break
    tacc = nan
    for c in reversed(cycles):
        if abs(c["U"] - u) <= 0.01*abs(u):
            tacc = c["tStart"]
        else:
            break
    result["tacc1"] = tacc
    return result


def fmt(v, spec):
    return "nan" if v != v else spec % v


def write_table(results, path):
    cols = ("f", "Uc", "U", "Uw", "t90", "tacc1", "etaF", "etaFw", "CT",
            "CD", "CF", "CTw", "St", "Re", "Ures", "change", "steady",
            "cycles")
    with open(path, "w") as out:
        out.write("# robot fish runs (robotFishResults.py): the"
                  " last complete period of each case\n")
        out.write("# f [Hz], Uc inlet speed [m/s] (0 still water), U ground"
                  " speed [m/s], Uw = U + Uc speed through the water [m/s],\n"
                  "# t90 time to 90 % of U [s], tacc1 start of the periods"
                  " within 1 % of U [s], etaF Froude efficiency (ground\n"
                  "# speed), etaFw (water speed), CT CD CF thrust, drag, net"
                  " force coefficients of swimPerf (its coefficients/q:"
                  " 2D 1/2 rho U^2 BL span, 3D 1/2 rho U^2 BL^2),\n"
                  "# CTw at Uw, St = f App/Uw,\n"
                  "# Re = Uw BL/nu, Ures residual oscillation of U, change of"
                  " <U> from the period before, steady flag, cycles run\n")
        out.write("# " + " ".join(cols) + "\n")
        for r in results:
            out.write(" ".join(fmt(r[c], "%.6g") for c in cols) + "\n")


def write_markdown(results, path):
    with open(path, "w") as out:
        out.write("| f [Hz] | flow | periods | U [m/s] | U [BL/s] | U_w [m/s]"
                  " | t90 [s] | t(1 %) [s] | η_F | η_F,w | C_T | C_D | C_F"
                  " | St | Re | last change |\n")
        out.write("|" + "---|"*16 + "\n")
        for r in results:
            out.write("| %g | %s | %d | %s | %s | %s | %s | %s | %s | %s | %s"
                      " | %s | %s | %s | %s | %s |\n" % (
                          r["f"], r["env"], r["cycles"], fmt(r["U"], "%.4f"),
                          fmt(r["U"]/r["BL"], "%.3f"), fmt(r["Uw"], "%.4f"),
                          fmt(r["t90"], "%.2f"), fmt(r["tacc1"], "%.2f"),
                          fmt(r["etaF"], "%.3f"), fmt(r["etaFw"], "%.3f"),
                          fmt(r["CT"], "%.4f"), fmt(r["CD"], "%.4f"),
                          fmt(r["CF"], "%.2e"), fmt(r["St"], "%.3f"),
                          fmt(r["Re"], "%.3g"),
                          fmt(100*r["change"], "%+.2f %%")))


def plot(results, path, title):
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for k, r in enumerate(results):
        ts = [b["time"] for b in r["body"]]
        us = [b["speed"]/r["BL"] for b in r["body"]]
        style = "-" if r["env"] == "still" else "--"
        ax.plot(ts, us, style, color="C%d" % (int(round(r["f"])) % 10),
                lw=1, label="f = %g Hz, %s" % (r["f"], r["env"]))
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("ground speed U/BL [1/s]  (> 0 head first)")
    ax.set_title(title)
    ax.legend(loc="lower right", fontsize="small")
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("cases", nargs="+", help="case directories")
    parser.add_argument("--plot", help="speed-history image to write")
    parser.add_argument("--table", help="whitespace table to write")
    parser.add_argument("--markdown", help="markdown table to write")
    parser.add_argument("--title", default="robot fish: speed from rest",
                        help="the plot's title (say the dimension and mesh)")
    args = parser.parse_args()

    results = sorted((analyse(c) for c in args.cases),
                     key=lambda r: (r["f"], r["Uc"]))
    for r in results:
        print("%s: f = %g Hz, %s (inlet %g m/s), %d complete periods, t = %g s,"
              " travelled %.3f BL" % (r["case"], r["f"], r["env"], r["Uc"],
                                      r["cycles"], r["tEnd"],
                                      r["x"]/r["BL"]))
        if not r["cycles"]:
            continue
        print("  period means U [m/s]: " + " ".join(
            "%.4f" % c["U"] for c in r["cycleRows"]))
        print("  last period: U = %.4f m/s = %.3f BL/s = %.3f BL/cycle"
              " (ground), U + Uc = %.4f m/s through the water; change from"
              " the period before %s, residual oscillation %s"
              % (r["U"], r["U"]/r["BL"], r["U"]/(r["f"]*r["BL"]), r["Uw"],
                 fmt(100*r["change"], "%+.2f %%"),
                 fmt(100*r["Ures"], "%.2f %%")))
        print("  t90 = %s s, periods within 1 %% from t = %s s; Froude"
              " efficiency %s (ground), %s (water); CT %s, CD %s, CF %s"
              " (CT at Uw %s); St %s, Re %s" % (
                  fmt(r["t90"], "%.3g"), fmt(r["tacc1"], "%.3g"),
                  fmt(r["etaF"], "%.3f"), fmt(r["etaFw"], "%.3f"),
                  fmt(r["CT"], "%.4g"), fmt(r["CD"], "%.4g"),
                  fmt(r["CF"], "%.3g"), fmt(r["CTw"], "%.4g"),
                  fmt(r["St"], "%.3f"), fmt(r["Re"], "%.3g")))
    if args.table:
        write_table(results, args.table)
        print("wrote %s" % args.table)
    if args.markdown:
        write_markdown(results, args.markdown)
        print("wrote %s" % args.markdown)
    if args.plot:
        plot(results, args.plot, args.title)
        print("wrote %s" % args.plot)


if __name__ == "__main__":
    main()
