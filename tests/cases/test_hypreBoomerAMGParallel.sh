#!/usr/bin/env bash
# hypreBoomerAMG on 2 ranks (swimLinearSolvers): the cownose ray tutorial
# (overset; simple decomposition 1 x 2 x 1 cuts the ray's block, so its p
# matrix has processor-patch and remote-donor couplings), 3 steps with p
# solved to 1e-9 (relTol 0), U, k and omega to 1e-10, PBiCGStab +
# hypreBoomerAMG:
#  (a) parallel global (the default: one AMG over both ranks, the couplings
#      as off-rank columns) and parallel blockJacobi (each rank's AMG of its
#      own rows) give the same p and U (reconstructPar) to 1e-6 of their
#      range: the preconditioner does not change the solution; both are the
#      serial run's to 1e-5 (the decomposed run's own difference, which
#      PBiCGStab + DILU shows too: 1.5e-6 of U's range);
#  (b) global's iterations per p solve stay within 1.5 times the serial
#      ones (block-Jacobi's do not: 24.6 against 6.0);
#  (c) block-Jacobi takes more iterations per solve than global.
. "$(dirname "$0")/lib/common.sh"
start=$SECONDS

freshCase "$SWIM_TOP/tutorials/selfPropelled/cownoseRay" rayAMGParallel
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "ray mesh"; }
setControl "libs (overset swimOverset swimLinearSolvers swimFunctionObjects)" \
    "adjustTimeStep no" "deltaT 0.005" "endTime 0.015" "writeControl timeStep" \
    "writeInterval 3" "writeFormat ascii" "writePrecision 17" \
    "functions/pIterations { type solverIterations; libs (swimFunctionObjects); fields (p); }"
setEntry system/fvSolution "solvers/(U|k|omega).*/tolerance" 1e-10
simpleDecomposition 2 "(1 2 1)"

# runRay NAME RANKS PARALLEL: a copy of the meshed case, p by PBiCGStab +
# hypreBoomerAMG with "parallel PARALLEL", run on RANKS ranks (and
# reconstructed)
runRay() {
    local c="$WORK/rayAMG$1"
    rm -rf "$c"
    cp -r "$WORK/rayAMGParallel" "$c"
    cd "$c"
    for p in p pFinal; do
        setEntry system/fvSolution solvers/$p \
            "{ solver PBiCGStab; preconditioner { preconditioner hypreBoomerAMG; parallel $3; } tolerance 1e-9; relTol 0; }"
    done
    if [ "$2" -eq 1 ]; then
        run overPimpleDyMFoam
    else
        runDecomposed overPimpleDyMFoam
        run reconstructPar -latestTime
    fi
}
runRay Serial 1 global
runRay Global 2 global
runRay BlockJacobi 2 blockJacobi

"$SWIMFOAM_PYTHON" - "$WORK/rayAMGSerial" "$WORK/rayAMGGlobal" "$WORK/rayAMGBlockJacobi" <<'PY' \
    || fail "2 ranks against serial"
import sys
import numpy as np
import swimfoam
from swimfoam.fields import read_scalar_list, read_vector_list
serial, glob, jacobi = sys.argv[1:4]
read = {"p": read_scalar_list, "U": read_vector_list}
for ref, c, tol in ((jacobi, glob, 1e-6), (serial, glob, 1e-5), (serial, jacobi, 1e-5)):
    for f in ("p", "U"):
        a, b = (read[f](f"{d}/0.015/{f}") for d in (ref, c))
        scale = np.ptp(a)
        d = abs(a - b).max()/scale
        print(f"{f}: {c.rsplit('/', 1)[-1]} against {ref.rsplit('/', 1)[-1]}: "
              f"max difference / range = {d:.3g} (< {tol:g})")
        assert a.shape == b.shape and d < tol
its = {}
for c in (serial, glob, jacobi):
    t = swimfoam.read_table(f"{c}/postProcessing/pIterations/0/solverIterations.dat")
    its[c] = t["p_iters"].sum()/t["p_solves"].sum()
print(f"iterations per p solve: serial {its[serial]:.2f}, 2 ranks global {its[glob]:.2f} "
      f"({its[glob]/its[serial]:.2f}x), blockJacobi {its[jacobi]:.2f} "
      f"({its[jacobi]/its[serial]:.2f}x)")
assert its[glob] <= 1.5*its[serial]
assert its[jacobi] > its[glob]
PY
pass "ray on 2 ranks: the same fields; global AMG within 1.5x the serial iterations, fewer than block-Jacobi ($((SECONDS - start)) s)"
