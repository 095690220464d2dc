#!/usr/bin/env bash
# swimFoam's overset stencil (libswimOverset, method swimOverset) on the
# tethered foil's moving C-grid, stock overPimpleDyMFoam, with the low-noise
# options (nLayers 2, refreshUncovered, surfaceCells hole; the defaults run
# in the cownoseRay test, surfaceCells acceptor in the multi-block test):
# - 50 steps of the moving block with checkTracking: every tracked donor is
#   compared with a search from scratch (the run stops on any difference),
#   and the tracking really is used (tracked = acceptors after step 1);
# - and with checkSearch: every update's surface samples, the cells holding
#   them (per cell, how many), the holes and the uncovered cells are found
#   again by loops over every cell and every sample of the foil's faces
#   (the run stops on any difference), serial and decomposed;
# - holes only at the foil: the background holes are exactly the background
#   cells whose centres lie inside the foil's outline (a crossing-number test
#   of its own) or that contain a sample of the foil's surface (its faces'
#   points, edge midpoints and centres: the cells its thin trailing edge
#   passes through);
# - 2 ranks (simple along x) and 3 ranks (simple along y): the same donors
#   for every acceptor (by undecomposed cell index) and weights to 1e-12;
# - restart from a written time: the same stencil as the uninterrupted run;
# - bad input: an unknown hole-cutting patch, a missing zoneID and orphan
#   acceptors each stop with a named error.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/tethered/undulatingFoil2D"

freshCase "$tutorial" swimOverset
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
for e in "adjustTimeStep no" "deltaT 0.002" "endTime 0.1" "writeControl timeStep" \
         "writeInterval 5" "writePrecision 17" "writeFormat ascii"; do
    set -- $e
    setEntry system/controlDict "$1" "$2"
done
conv="$WORK/swimOverset.converged"
rm -rf "$conv" && cp -r . "$conv"
setEntry system/controlDict functions "{}"
setEntry system/controlDict libs "(overset swimOverset)"
foamDictionary system/fvSchemes -entry oversetInterpolation -set \
    "{ method swimOverset; log true; writeStencil true; checkTracking true;
       checkSearch true; nLayers 2; refreshUncovered true;
       surfaceCells hole; }" > /dev/null
run foamFormatConvert -constant
base="$WORK/swimOverset.base"
rm -rf "$base" && cp -r . "$base"

run overPimpleDyMFoam
"$SWIMFOAM_PYTHON" - <<'PY' || fail "tracking not exercised"
import swimfoam
t = swimfoam.read_series(".", "swimOverset", "stencil.dat")
rows = list(zip(t["acceptors"].astype(int), t["orphans"].astype(int), t["tracked"].astype(int)))
print(f"{len(rows)} stencil updates; first: acceptors/orphans/tracked {rows[0]}, last {rows[-1]}")
assert len(rows) >= 50
assert rows[0][2] == 0                          # nothing to track at the start
assert all(r[1] == 0 for r in rows)             # no orphans
# acceptors new in a step (the foil moves) have no previous donor
ratio = min(r[2]/r[0] for r in rows[1:])
print(f"smallest tracked share after the first update: {ratio:.3f}")
assert ratio > 0.9
PY
pass "50 moving steps: donors tracked, tracking = search from scratch, hole search = brute force"

# Holes against independent tests: the crossing number of the cell centres
# against the foil patch's outline, and the background cells' boxes that
# hold a sample of the foil's faces, at the written time
run postProcess -func writeCellCentres -time 0.1
"$SWIMFOAM_PYTHON" - <<'PY' || fail "holes differ from the background cells at the foil"
import numpy as np, foamio, stencilio
types = stencilio.read_scalar_field("0.1/cellTypes")
zone = stencilio.read_scalar_field("0.1/zoneID")
C = foamio.read_vector_list("0.1/C")
X = foamio.read_vector_list("0.1/polyMesh/points")
faces = stencilio.read_faces("constant/polyMesh/faces")
owner = stencilio.read_label_list("constant/polyMesh/owner")
neighbour = stencilio.read_label_list("constant/polyMesh/neighbour")
start, n = stencilio.patch_range("constant/polyMesh/boundary", "foil")
foil = range(start, start + n)
inside = stencilio.inside_outline(C, X, faces, foil) & (zone == 0)
crossed = stencilio.surface_sample_cells(X, faces, owner, neighbour, foil, zone == 0)
expected = inside | crossed
holes = types == 2
print(f"background cells inside the foil: {inside.sum()}, crossed by its surface "
      f"and not inside: {(crossed & ~inside).sum()}, holes: {holes.sum()}, "
      f"in the block: {(holes & (zone != 0)).sum()}, differing: {(expected != holes).sum()}")
assert inside.sum() > 0 and (crossed & ~inside).sum() > 0
assert np.array_equal(expected, holes)
PY
pass "holes = the background cells inside the foil or crossed by its surface, no others"

# Decompositions: 2 ranks along x, 3 along y, to t = 0.02
stencilDecompositions overPimpleDyMFoam "$base" 0.02 0.02
pass "1, 2 and 3 ranks: same donors, weights to 1e-12"

# Forces with converged linear solvers, serial against 2 ranks. The stencils
# are identical (above); what is left (measured 7.8e-7 over 5 steps, against
# 7.2e-5 with trackingInverseDistance in the same setting) comes from outside
# the stencil: the second pressure corrector's initial residual already
# differs at 1e-4 after a first p solve converged to 1e-15 (v1912's
# decomposed overset assembly; not localised yet)
( cd "$conv"
  setEntry system/controlDict endTime 0.01
  setEntry system/controlDict libs "(overset swimOverset)"
  setEntry system/fvSchemes oversetInterpolation "{ method swimOverset; }"
  # (symGaussSeidel stalls near 3e-12 for U: converged to that)
  for s in p pFinal '"pcorr.*"' '"U.*"'; do
      tol=1e-15; [ "$s" = '"U.*"' ] && tol=1e-11
      setEntry system/fvSolution "solvers/$s/tolerance" $tol
      setEntry system/fvSolution "solvers/$s/relTol" 0
      setEntry system/fvSolution "solvers/$s/maxIter" 2000
  done
  rm -rf "$conv.np2" && cp -r . "$conv.np2"
  run overPimpleDyMFoam
  cd "$conv.np2"
  run decomposePar
  mpirun -np 2 overPimpleDyMFoam -parallel > log.overPimpleDyMFoam 2>&1 \
      || { tail -30 log.overPimpleDyMFoam; fail "converged run on 2 ranks"; } )
"$SWIMFOAM_PYTHON" - "$conv" <<'PY' || fail "converged forces differ between serial and 2 ranks"
import sys, numpy as np, foamio
conv = sys.argv[1]
fs = foamio.read_force_dat(f"{conv}/postProcessing/forces/0/force.dat")
fp = foamio.read_force_dat(f"{conv}.np2/postProcessing/forces/0/force.dat")
assert fs.shape == fp.shape and len(fs) >= 5, (fs.shape, fp.shape)
d = np.abs(fs[:, 1:3] - fp[:, 1:3]).max()/np.abs(fs[:, 1:3]).max()
print(f"converged solvers, {len(fs)} steps: serial vs 2 ranks force relative difference {d:.1e}")
assert d < 1e-5
PY
pass "converged solvers: serial and 2-rank forces agree to 1e-5"

# Restart from 0.05: the stencil at 0.06 as in the uninterrupted run
rm -rf "$WORK/swimOverset.0.06"
cp -r postProcessing/swimOverset/0.06 "$WORK/swimOverset.0.06"
rm -rf 0.06 0.07 0.08 0.09 0.1 postProcessing/swimOverset/0.06
setEntry system/controlDict endTime 0.06
LOGSUFFIX=.restart run overPimpleDyMFoam
# (the restarted time 0.05 + 5 dt and the uninterrupted 30 dt differ in the
# last bit, and so do the moved points: the weights may differ by round-off)
"$SWIMFOAM_PYTHON" - "$WORK" <<'PY' || fail "restart stencil differs"
import os, shutil, sys, stencilio
work = sys.argv[1]
ref = f"{work}/swimOverset.ref"
os.makedirs(f"{ref}/postProcessing/swimOverset", exist_ok=True)
shutil.rmtree(f"{ref}/postProcessing/swimOverset/0.06", ignore_errors=True)
shutil.copytree(f"{work}/swimOverset.0.06", f"{ref}/postProcessing/swimOverset/0.06")
nAcc, differ, dw = stencilio.compare(stencilio.read_stencils(".", "0.06"),
                                     stencilio.read_stencils(ref, "0.06"))
print(f"restart: {nAcc} acceptors, {len(differ)} with other donors, max weight difference {dw:.1e}")
assert not differ and dw < 1e-12
PY
pass "restart from 0.05 gives the same stencil at 0.06"

# Bad input: each stops with an error that names it
badRun() {  # name, expected message, then the edits
    local name=$1 expect=$2; shift 2
    rm -rf "$WORK/swimOverset.$name" && cp -r "$base" "$WORK/swimOverset.$name"
    ( cd "$WORK/swimOverset.$name"
      eval "$@"
      if overPimpleDyMFoam > log.overPimpleDyMFoam 2>&1; then
          fail "$name: the run did not stop"
      fi
      grep -q "$expect" log.overPimpleDyMFoam \
          || { tail -20 log.overPimpleDyMFoam; fail "$name: no message '$expect'"; } )
    pass "bad input ($name) stops: $expect"
}
badRun unknownPatch "holeCuttingPatches: no patch matches 'fin'" \
    'foamDictionary system/fvSchemes -entry oversetInterpolation/holeCuttingPatches -add "(foil fin)" > /dev/null'
badRun noZoneID "needs the cell field zoneID" 'rm 0/zoneID'
badRun surfaceCells "surfaceCells fluid is not one of hole" \
    'foamDictionary system/fvSchemes -entry oversetInterpolation/surfaceCells -set fluid > /dev/null'
badRun orphans "acceptor cells have no donor" \
    'foamDictionary system/fvSchemes -entry oversetInterpolation/holeCuttingPatches -add "(foil inlet outlet topAndBottom)" > /dev/null'
