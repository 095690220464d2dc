#!/usr/bin/env bash
# The hypreBoomerAMG preconditioner (swimLinearSolvers):
#  (a) the steady Laplace equation on a 24^3 unit cube, T = -1 and 1 on two
#      opposite faces, zero gradient elsewhere: PCG + hypreBoomerAMG to 1e-12
#      gives the exact solution T = 2x - 1 at the cell centres (the
#      discretisation is exact for a linear field) to 1e-9, in at most 1/4
#      of the iterations of PCG + DIC to the same tolerance; a control out
#      of range or an unknown parallel mode stops the run with its keyword
#      and the accepted values;
#  (b) the cownose ray tutorial (overset, v1912's extended addressing with
#      the donor-acceptor rows), 3 steps with p solved to 1e-9 (relTol 0):
#      PBiCGStab + hypreBoomerAMG gives the fields of PBiCGStab + DILU to
#      1e-6 of their range, in fewer iterations per solve.
. "$(dirname "$0")/lib/common.sh"
start=$SECONDS

# internalField of a field file, through foamDictionary, as numbers
values() {
    "$SWIMFOAM_PYTHON" - "$1" <<'PY'
import sys
from swimfoam import foam_dictionary
text = foam_dictionary(sys.argv[1], "-precision", "17", "-entry", "internalField", "-value")
body = text[text.index("(") + 1:text.rindex(")")]
print(" ".join(body.replace("(", " ").replace(")", " ").split()))
PY
}

# (a) Laplace
laplace() {
    freshCase "$SWIM_TOP/tests/cases/laplacianBox" "$1"
    run blockMesh
    foamDictionary system/fvSolution -entry solvers/T/preconditioner -set "$2" > /dev/null
    run laplacianFoam
}
laplace laplaceAMG hypreBoomerAMG
run postProcess -func writeCellCentres -time 1
values 1/T > T.txt
values 1/Cx > Cx.txt
laplace laplaceDIC DIC
"$SWIMFOAM_PYTHON" - "$WORK/laplaceAMG" "$WORK/laplaceDIC" <<'PY' || fail "Laplace equation"
import sys
import numpy as np
import swimfoam
amg, dic = sys.argv[1:3]
T = np.loadtxt(f"{amg}/T.txt")
x = np.loadtxt(f"{amg}/Cx.txt")
err = abs(T - (2*x - 1)).max()
its = [swimfoam.read_table(f"{c}/postProcessing/TIterations/0/solverIterations.dat")["T_iters"][-1]
       for c in (amg, dic)]
print(f"Laplace 24^3: max |T - (2x - 1)| = {err:.3g}; iterations AMG {its[0]:g}, DIC {its[1]:g}")
assert len(T) == 24**3 and err < 1e-9
assert its[0] <= its[1]/4
PY
pass "Laplace equation: exact solution, AMG iterations <= DIC's / 4"

# rejected NAME "CONTROL VALUE" MESSAGE: laplacianFoam with hypreBoomerAMG's
# control set so stops with MESSAGE (log.laplacianFoam.NAME)
rejected() {
    foamDictionary system/fvSolution -entry solvers/T/preconditioner \
        -set "{ preconditioner hypreBoomerAMG; $2; }" > /dev/null
    if laplacianFoam > "log.laplacianFoam.$1" 2>&1; then
        fail "$2 accepted"
    fi
    grep -qF "$3" "log.laplacianFoam.$1" \
        || { tail "log.laplacianFoam.$1"; fail "$2: no message '$3'"; }
}
laplace laplaceBad hypreBoomerAMG
# A control out of range stops the run, naming the keyword and the range
rejected threshold "strongThreshold 1.5" \
    "strongThreshold 1.5 out of range; accepted: 0 < strongThreshold < 1"
pass "strongThreshold out of range: stops with the keyword and its range"
# An unknown parallel mode, naming the keyword and the modes
rejected parallel "parallel local" \
    "parallel 'local' unknown; accepted: 2(blockJacobi global)"
pass "unknown parallel mode: stops with the keyword and the modes"

# (b) The ray, overset
freshCase "$SWIM_TOP/tutorials/selfPropelled/cownoseRay" rayAMG
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "ray mesh"; }
for v in DILU hypreBoomerAMG; do
    c="$WORK/ray$v"
    rm -rf "$c"
    cp -r "$WORK/rayAMG" "$c"
    cd "$c"
    setControl "libs (overset swimOverset swimLinearSolvers swimFunctionObjects)" \
        "adjustTimeStep no" "deltaT 0.005" "endTime 0.015" "writeControl timeStep" \
        "writeInterval 3" "writeFormat ascii" "writePrecision 17" \
        "functions/pIterations { type solverIterations; libs (swimFunctionObjects); fields (p); }"
    for p in p pFinal; do
        foamDictionary system/fvSolution -entry solvers/$p -set \
            "{ solver PBiCGStab; preconditioner $v; tolerance 1e-9; relTol 0; }" > /dev/null
    done
    run overPimpleDyMFoam
    values 0.015/p > p.txt
    values 0.015/U > U.txt
done
"$SWIMFOAM_PYTHON" - "$WORK/rayDILU" "$WORK/rayhypreBoomerAMG" <<'PY' || fail "ray: same solution"
import sys
import numpy as np
import swimfoam
a, b = sys.argv[1:3]
for f in ("p", "U"):
    fa, fb = np.loadtxt(f"{a}/{f}.txt"), np.loadtxt(f"{b}/{f}.txt")
    scale = np.ptp(fa)
    d = abs(fa - fb).max()/scale
    print(f"ray, 3 steps: {f}: max difference / range = {d:.3g} (range {scale:.4g})")
    assert fa.shape == fb.shape and d < 1e-6
its = []
for c in (a, b):
    t = swimfoam.read_table(f"{c}/postProcessing/pIterations/0/solverIterations.dat")
    its.append(t["p_iters"].sum()/t["p_solves"].sum())
print(f"iterations per p solve: DILU {its[0]:.1f}, hypreBoomerAMG {its[1]:.1f}")
assert its[1] < its[0]
PY
pass "ray: PBiCGStab + hypreBoomerAMG gives PBiCGStab + DILU's fields ($((SECONDS - start)) s)"
