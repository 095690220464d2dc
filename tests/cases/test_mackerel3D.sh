#!/usr/bin/env bash
# Borazjani & Sotiropoulos 2008's tethered 3D mackerel (tethered/mackerel3D: fishBody STL,
# snappyHexMesh overset block merged into the still background, laminar)
# meshed at St = 0.6, Re = 300 and run for three fixed steps: the mesh is
# valid before and after the motion; the body swimGeometry wrote and the
# body the mesh cut out hold the volume of the fishBody outline's closed
# form; Allrun's inflow and viscosity give Re = U L/nu = 300 and its
# frequency St = f A/U = 0.6 with the envelope's tail excursion; every point
# of the body's surface sits where the closed-form body wave (Borazjani & Sotiropoulos 2008 Eqs.
# 9-10, an independent implementation) puts it; the impulsively started
# body feels a drag-type force (pressure and viscous parts both resisting).
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/tethered/mackerel3D"
steps=3
dt=0.002

freshCase "$tutorial" mackerel3D
./Allclean > /dev/null
./Allrun -meshOnly -St 0.6 -Re 300 > log.Allrun 2>&1 \
    || { tail log.Allrun; fail "mesh generation"; }
grep -q "Mesh OK" log.checkMesh || fail "checkMesh of the merged mesh"
cells=$(meshCells)
pass "mesh: $cells cells; checkMesh OK"

"$SWIMFOAM_PYTHON" - <<'PY' || fail "body volume, Re or St"
import math, fishoutline, swimfoam
fishoutline.check_case_volumes(fishoutline.volume(1, 0.1, 0.2, 0.8, 0.2, 0.02),
                               background=7*1*2,
                               block=1.344*0.32*0.384)

# Re and St from the case's own files
nu = swimfoam.scalar("constant/transportProperties", "nu")
kind, inlet = swimfoam.value("0/U", "boundaryField/inlet/value").split(None, 1)
assert kind == "uniform", f"0/U: inlet value is {kind}, uniform expected"
U = float(inlet.strip("()").split()[0])
kin = "swimmerMotionCoeffs/kinematics/"
L = swimfoam.scalar("constant/dynamicMeshDict", kin + "length")
f = swimfoam.scalar("constant/dynamicMeshDict", kin + "frequency")
A = 2*L*(0.02 - 0.08 + 0.16)
print(f"U = {U} m/s, L = {L} m, nu = {nu:.6g} m^2/s: Re = {U*L/nu:.6g}; "
      f"f = {f} Hz: St = f A/U = {f*A/U:.6g}")
# foamDictionary -set writes 6 significant digits (nu = 0.00333333)
assert abs(U*L/nu/300 - 1) < 1e-5 and abs(f*A/U/0.6 - 1) < 1e-5
PY
pass "body volume against the fishBody closed form; Re = 300, St = 0.6"

setControl "adjustTimeStep no" "deltaT $dt" "endTime $("$SWIMFOAM_PYTHON" -c "print($steps*$dt)")" \
           "writeControl timeStep" "writeInterval $steps" "writePrecision 17" \
           "writeFormat ascii"
solver=$(foamDictionary -entry application -value system/controlDict)
run "$solver"
end=$(ls -d 0.[0-9]* | sort -g | tail -1)

LOGSUFFIX=.moved run checkMesh -time "$end"
grep -q "Mesh OK" log.checkMesh.moved || fail "checkMesh of the moved mesh at $end"
pass "moved mesh at t = $end: checkMesh OK"

run surfaceMeshExtract -patches '(fish)' -latestTime fishEnd.obj
"$SWIMFOAM_PYTHON" - "$end" <<'PY' || fail "forces or body surface wrong"
import sys, math, numpy as np, foamio, swimfoam, fishoutline
end = sys.argv[1]
t = float(end)
perf = swimfoam.read_series(".", "swimPerf", "swimmingPerformance.dat")
assert perf.rows() >= 3 and np.isfinite(perf.array()).all(), "non-finite performance history"
last = perf.last()
print(f"t = {last['time']:g}: F = {last['F']:.4e} N/(kg/m^3) (pressure {last['Fp']:.4e}, "
      f"viscous {last['Fv']:.4e})")
# The impulsive start: the water resists, both parts along -e
assert last["F"] < 0 and last["Fp"] < 0 and last["Fv"] < 0

X0 = foamio.read_vector_list("constant/polyMesh/points")
P = foamio.read_vector_list(f"{end}/polyMesh/points")
label = {tuple(p): i for i, p in enumerate(P)}
S = np.array([[float(v) for v in l.split()[1:4]]
              for l in open("fishEnd.obj") if l.startswith("v ")])
idx = np.array([label[tuple(p)] for p in S])
X, P = X0[idx], P[idx]
f = 3.0                 # 5 St
Tr = 1/f                # the cosine ramp over one period
r = 0.5*(1 - math.cos(math.pi*t/Tr))
h = fishoutline.lateral_shift(X[:, 0], t, 1, 0.95, f, (0.02, -0.08, 0.16), r)
D = np.zeros_like(X)
D[:, 1] = h
err = np.abs(P - (X + D)).max()
tail = X[:, 0] > 0.9999
print(f"body surface: {len(X)} points; tail displacement {h[tail].mean():.6e} m "
      f"(r = {r:.5f}); max |moved - closed form| = {err:.2e} m")
assert np.abs(h).max() > 1e-5, "body hardly moved"
assert err < 1e-9
PY
pass "drag-type start; body surface = closed-form body wave"

# The sweep's summary on a synthetic sweep: St* and the values at St* by
# linear interpolation, the elongated-body efficiencies (swimEstimate at
# the slip of St* and of the study's St* = 1.08) against Eqs. 12-14 in
# closed form, and the note on Borazjani & Sotiropoulos 2008 Table 1's EBT-2 at Re 300
mkdir -p synthetic
cat > synthetic/sweep.dat <<'DAT'
# synthetic sweep
# St f F T D Fp Fv Pin etaFroude slip tStart tEnd
0 1 -0.026 0 0.026 -0.005 -0.021 0 nan nan 2 3
1.0 5 -0.004 0.05 0.054 0.05 -0.054 0.12 0.18 0.21052631578947367 1 2
1.1 5.5 0.002 0.058 0.056 0.058 -0.056 0.15 0.19 0.19138755980861244 1 2
DAT
for st in 1.0666666666666667 1.08; do
    d=synthetic/estimate$st
    mkdir -p "$d/system"
    slip=$("$SWIMFOAM_PYTHON" -c "print(repr(0.2/($st*0.95)))")
    cat > "$d/system/swimEstimateDict" <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object swimEstimateDict; }
elongatedBody
{
    length      1;
    wavelength  0.95;
    envelope    polynomial ((0.02 0) (-0.08 1) (0.16 2));
    slip        ($slip);
}
DICT
    run swimEstimate -case "$d"
done
"$SWIMFOAM_PYTHON" "$SWIM_TOP/studies/mackerel3D/sweepSummary.py" --case "$tutorial" summary synthetic/sweep.dat 300 \
    synthetic/estimate1.0666666666666667/postProcessing/swimEstimate/elongatedBody.csv \
    synthetic/estimate1.08/postProcessing/swimEstimate/elongatedBody.csv \
    > log.sweepSummary 2>&1 || { tail log.sweepSummary; fail "sweepSummary.py summary"; }
"$SWIMFOAM_PYTHON" - <<'PY' || fail "sweep summary wrong"
import math, swimfoam
at = swimfoam.read_table("synthetic/summary.dat").last()
# <F> = -0.004 at 1.0, +0.002 at 1.1: zero at 1.0 + 0.1*2/3
st = 1 + 0.1*0.004/0.006
assert abs(at["StStar"] - st) < 1e-12, at
assert abs(at["etaFroude"] - (0.18 + (st - 1)/0.1*0.01)) < 1e-12, at
alpha = 0.95/(2*math.pi)*(-0.08 + 2*0.16)/(0.02 - 0.08 + 0.16)
beta = 0.2/(st*0.95)
e1 = (1 + beta)/2
e2 = e1 - alpha**2*beta**2/(2*(1 + beta))
assert abs(at["etaEBT"] - e1) < 1e-9 and abs(at["etaEBT2"] - e2) < 1e-9, (at, e1, e2)
beta = 0.2/(1.08*0.95)
e1 = (1 + beta)/2
e2 = e1 - alpha**2*beta**2/(2*(1 + beta))
assert abs(at["etaEBTStudy"] - e1) < 1e-9 and abs(at["etaEBT2Study"] - e2) < 1e-9, (at, e1, e2)
text = open("synthetic/summary.md").read()
note = f"eta_EBT {100*e1:.2f} % (Table 1: 59.3), eta_EBT-2 {100*e2:.2f} % (Table 1: 59.5)"
assert note in text, note
assert "the table's EBT-2 exceeds its EBT" in text
print(f"St* = {st:.4f}; at the study's St* = 1.08, Eqs. 12-13: {100*e1:.2f} / {100*e2:.2f} % "
      f"(Borazjani & Sotiropoulos 2008 Table 1: 59.3 / 59.5)")
PY
pass "sweep summary: St*, the values at St*, Eqs. 12-14, the Table 1 note"

# Allrun -caudalSpan: the body meshed with a 0.1 L fin holds the closed
# form's volume with that span (not the default 0.2 L's); a span <= 0 is
# refused naming the keyword
freshCase "$tutorial" mackerel3DSpan
./Allclean > /dev/null
./Allrun -meshOnly -St 0.6 -caudalSpan 0.1 > log.Allrun 2>&1 \
    || { tail log.Allrun; fail "mesh generation with -caudalSpan 0.1"; }
"$SWIMFOAM_PYTHON" - <<'PY' || fail "body volume with -caudalSpan 0.1"
import fishoutline
V, Vdefault = (fishoutline.volume(1, 0.1, 0.2, 0.8, S, 0.02) for S in (0.1, 0.2))
print(f"closed form: span 0.1 L {V:.6e} m^3, 0.2 L {Vdefault:.6e} m^3")
assert Vdefault/V - 1 > 0.01, "the two spans' volumes are too close to tell apart"
fishoutline.check_case_volumes(V, background=7*1*2, block=1.344*0.32*0.384)
PY
pass "-caudalSpan 0.1: the body's volume is the closed form's with that span"
./Allclean > /dev/null
if ./Allrun -meshOnly -caudalSpan 0 > log.Allrun.bad 2>&1; then
    fail "-caudalSpan 0 accepted"
fi
grep -q "caudalSpan" log.Allrun.bad log.swimGeometry 2>/dev/null || { tail log.Allrun.bad; fail "-caudalSpan 0: no error naming caudalSpan"; }
pass "-caudalSpan 0 refused, naming caudalSpan"
