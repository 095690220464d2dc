#!/usr/bin/env bash
# finRegionLoads on the tethered undulating foil (2D overset, stock
# overPimpleDyMFoam + swimmerMotion) for a few fixed steps: the foil split
# into 4 chordwise x 2 spanwise (upper/lower) regions; the regions' pressure
# and viscous forces and moments add up to the patch totals of OpenFOAM's
# forces function object on the same patch and moment point (the integration
# swimForces wraps: swimForces::total() is its sum) to round-off, also on 2
# ranks, which give the serial region loads to the overset tolerance of
# test_undulatingFoil; bad input names the keyword. Then the 3D cownose ray
# (3 steps): the same sums with the moment point carried by the surge, the
# left fin's regions mirroring the right fin's, and swimPlotRegionLoads.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/tethered/undulatingFoil2D"

regions="{ type finRegionLoads; libs (swimFunctionObjects); patches (foil);
  rhoInf 1; momentPoint (0.25 0 0); chordwise { bins 4; } spanwise { bins 2; } }"

# checkSums NREGIONS NSTEPS : in the current case, the regions' loads
# (postProcessing/regions) add up to the forces function object's pressure
# and viscous totals (force.dat, moment.dat); moments about the same point,
# carried by the body's surge when it moves
checkSums() {
    "$SWIMFOAM_PYTHON" - "$1" "$2" <<'PY' || fail "$PWD: region loads do not add up to the forces function object's totals"
import sys, numpy as np, swimfoam
nRegions, nSteps = int(sys.argv[1]), int(sys.argv[2])
r = swimfoam.read_table("postProcessing/regions/0/regionLoads.dat")
f = swimfoam.read_table("postProcessing/forces/0/force.dat")
m = swimfoam.read_table("postProcessing/forces/0/moment.dat")
regions = sorted({n.split("_")[0] for n in r.names if n != "time"})
assert len(regions) == nRegions and r.rows() == nSteps, (regions, r.rows())
assert np.array_equal(r["time"], f["Time"])
# every region holds faces (regions.dat counts them)
counts = swimfoam.read_table("postProcessing/regions/0/regions.dat")["faces"]
assert len(counts) == nRegions and min(counts) > 0, counts
# the moment point's displacement with the body: its position x along the
# swimming direction (swimmingPerformance, same times), zero when tethered
b = swimfoam.read_table("postProcessing/swimmerMotion/0/body.dat")
e = swimfoam.header_vector(b, "direction")
perf = swimfoam.read_table("postProcessing/swimPerf/0/swimmingPerformance.dat")
x = dict(zip(perf["time"], perf["x"]))
shift = np.array([x[t]*e for t in r["time"]])
worst = 0
for part, table, ref in (("Fp", f, "pressure"), ("Fv", f, "viscous"),
                         ("Mp", m, "pressure"), ("Mv", m, "viscous")):
    total = table.array(*(f"{ref}_{c}" for c in "xyz"))
    if part[0] == "M":
        # M about P = M about the forces' CofR - (P - CofR) x F
        total = total - np.cross(shift, f.array(*(f"{ref}_{c}" for c in "xyz")))
    regionSum = sum(r.array(*(f"{g}_{part}_{c}" for c in ("xi", "eta", "zeta")))
                    for g in regions)
    err = np.abs(regionSum - total).max()/np.abs(total).max()
    print(f"{part}: sum over the {nRegions} regions vs forces' {ref} total: relative difference {err:.1e}"
          f" (last step total {total[-1]})")
    worst = max(worst, err)
    # not one region carrying it all: each region's share of the last step
    share = [np.linalg.norm(r.array(*(f"{g}_{part}_{c}" for c in ("xi", "eta", "zeta")))[-1])
             for g in regions]
    assert max(share) < 0.9*sum(share), (part, share)
assert worst < 1e-12, worst
PY
}

freshCase "$tutorial" finRegionLoads
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
setControl "adjustTimeStep no" "deltaT 0.002" "endTime 0.02" "writeControl timeStep" \
           "writeInterval 100" "writePrecision 17" "functions/regions $regions" \
           "libs (overset swimOverset)"
# swimFoam's stencil: the same donors on any decomposition (the tutorial's
# trackingInverseDistance picks them per processor: 1.1e-2 per region here)
setEntry system/fvSchemes oversetInterpolation/method swimOverset
rm -rf "$WORK/finRegionLoadsParallel"
cp -r . "$WORK/finRegionLoadsParallel"
run overPimpleDyMFoam

checkSums 8 10
pass "the regions' forces and moments add up to the patch totals"

cd "$WORK/finRegionLoadsParallel"
runDecomposed overPimpleDyMFoam
checkSums 8 10
pass "2 ranks: the regions add up to the totals"
"$SWIMFOAM_PYTHON" - <<PY || fail "decomposed region loads differ from serial"
import numpy as np, swimfoam
s = swimfoam.read_table("$WORK/finRegionLoads/postProcessing/regions/0/regionLoads.dat")
p = swimfoam.read_table("postProcessing/regions/0/regionLoads.dat")
assert s.names == p.names and s.rows() == p.rows()
rs = swimfoam.read_table("$WORK/finRegionLoads/postProcessing/regions/0/regions.dat")
rp = swimfoam.read_table("postProcessing/regions/0/regions.dat")
assert rs.names == rp.names and all((rs[n] == rp[n]).all() for n in rs.names), "different regions"
worst = {}
for part in ("Fp", "Fv", "Mp", "Mv"):
    cols = [n for n in s.names if f"_{part}_" in n]
    a, b = s.array(*cols)[-1], p.array(*cols)[-1]
    worst[part] = np.abs(a - b).max()/np.abs(a).max()
print("serial vs 2 ranks, last step: largest region difference relative to the largest region load:",
      ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
# the regions' sum, the net force (Fx, Fy), against its magnitude: the
# measure and bound of test_undulatingFoil (last step of 10, 2e-3)
net = lambda t: sum(t.array(*(f"{g}_{q}_{c}" for c in ("xi", "eta")))[-1]
                    for g in sorted({n.split("_")[0] for n in t.names if n != "time"})
                    for q in ("Fp", "Fv"))
dnet = np.abs(net(s) - net(p)).max()/np.abs(net(s)).max()
print(f"serial vs 2 ranks, last step: net force relative difference {dnet:.1e}")
assert dnet < 2e-3
# a region's pressure force is several times the net force (the upper and
# lower surfaces' cancel), so the decomposed run's difference of the
# solution (the case's, not the function object's: the regions are the
# same and both runs' regions add up to their totals) is larger on it:
# measured 7.5e-4 before and 2.1e-3 after swimOverset's holeCells overlap
assert max(worst.values()) < 5e-3
PY
pass "2 ranks: same regions, matching region loads"


# Bad input stops the run with a message naming the keyword
cd "$WORK/finRegionLoads"
setControl "endTime 0.002"
badInput() {
    local keyword=$1 entry=$2
    setControl "functions/regions { type finRegionLoads; libs (swimFunctionObjects); $entry }"
    rm -rf 0.002 postProcessing/regions
    if overPimpleDyMFoam > log.bad 2>&1; then
        fail "finRegionLoads accepted $entry"
    fi
    grep -q "Keyword '$keyword' in dictionary.*regions" log.bad \
        || { tail -20 log.bad; fail "no error naming '$keyword' for $entry"; }
}
badInput bins "patches (foil); rhoInf 1; chordwise { bins 0; } spanwise { bins 2; }"
badInput patches "patches (fin); rhoInf 1; chordwise { bins 1; } spanwise { bins 1; }"
badInput axis "patches (foil); rhoInf 1; chordwise { bins 2; } spanwise { axis longitudinal; bins 2; }"
pass "bins < 1, an unknown patch and a repeated axis are refused naming the keyword"

# 3D: the cownose ray (one patch, surge body) for 3 steps with the
# tutorial's right-fin regions, a 3 x 3 division of the whole ray, the left
# fin's mirror of the right fin's regions and OpenFOAM's forces: the whole
# ray's regions add up to the totals; the forward gait is mirror-symmetric,
# so each left-fin region carries the vertical force of its right-fin image
freshCase "$SWIM_TOP/tutorials/selfPropelled/cownoseRay" finRegionLoadsRay
./Allclean > /dev/null
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "ray mesh generation"; }
setControl "adjustTimeStep no" "deltaT 0.01" "endTime 0.03" "writeControl timeStep" \
    "writeInterval 100" "writePrecision 17" \
    "functions/regions { type finRegionLoads; libs (swimFunctionObjects); patches (ray);
       rhoInf 1000; chordwise { bins 3; } spanwise { bins 3; } }" \
    "functions/leftFin { type finRegionLoads; libs (swimFunctionObjects); patches (ray);
       rhoInf 1000; chordwise { bins 3; range (0 0.45); outside exclude; }
       spanwise { bins 2; range (-0.35 -0.06); outside exclude; } }" \
    "functions/forces { type forces; libs (forces); patches (ray); rho rhoInf;
       rhoInf 1000; CofR (0 0 0); }"
# (the tutorial's start-up ramp: at 3 % of the amplitude by the last step;
# with a 0.05 s ramp, at 90 %, the mirror images differed by 2e-2 on the
# block snapped whole, before it was mirrored)
run "$(foamDictionary -entry application -value system/controlDict)"
checkSums 9 3
"$SWIMFOAM_PYTHON" - <<'PY' || fail "left and right fin regions not mirror images"
import numpy as np, swimfoam
right = swimfoam.read_table("postProcessing/finRegions/0/regionLoads.dat")
left = swimfoam.read_table("postProcessing/leftFin/0/regionLoads.dat")
def counts(name):
    return [int(n) for n in swimfoam.read_table(f"postProcessing/{name}/0/regions.dat")["faces"]]
# left spanwise bin 1 (-0.205, -0.06) mirrors right bin 0 (0.06, 0.205)
mirror = {f"c{i}s{j}": f"c{i}s{1 - j}" for i in range(3) for j in range(2)}
cr, cl = counts("finRegions"), counts("leftFin")
print("faces per right-fin region", cr, "left", cl)
assert sum(cr) > 0 and sorted(cr) == sorted(cl)
total = max(abs(right[f"{g}_Fp_zeta"][-1]) for g in mirror)
worst = max(abs(right[f"{g}_Fp_zeta"][-1] - left[f"{mirror[g]}_Fp_zeta"][-1])
            for g in mirror)/total
print(f"vertical pressure force, right vs mirrored left regions: largest difference "
      f"{worst:.1e} of the largest region's")
# the mesh is mirror-symmetric to round-off (its block meshed in one half
# and mirrored): measured 1.5e-6; 5e-4 with the block snapped whole
assert worst < 1e-4, worst
PY
pass "3D ray: the regions add up to the totals; the fins' regions mirror each other"

# swimPlotRegionLoads (tutorials/robot/cownoseRayRobot) writes the extremes
# of the file it plots (regionLoadsExtremes.dat)
run swimPlotRegionLoads --name finRegions --output regionLoads.png
"$SWIMFOAM_PYTHON" - <<'PY' || fail "swimPlotRegionLoads' extremes differ from the file's"
import numpy as np, swimfoam
r = swimfoam.read_table("postProcessing/finRegions/0/regionLoads.dat")
e = swimfoam.read_table("regionLoadsExtremes.dat")
row = {n: c[(e["chordwiseBin"] == 1) & (e["spanwiseBin"] == 0)] for n, c in e.items()}
assert len(row["Fzeta_min"]) == 1, e
for c, part in (("xi", "Fxi"), ("zeta", "Fzeta")):
    F = r[f"c1s0_Fp_{c}"] + r[f"c1s0_Fv_{c}"]
    assert row[part + "_min"][0] == F.min() and row[part + "_max"][0] == F.max(), (row, F)
M = np.linalg.norm([r[f"c1s0_Mp_{c}"] + r[f"c1s0_Mv_{c}"] for c in ("xi", "eta", "zeta")], axis=0)
assert abs(row["M_max"][0] - M.max()) <= 1e-12*M.max(), (row, M)
print(f"c1s0: F_zeta in [{row['Fzeta_min'][0]:.4g}, {row['Fzeta_max'][0]:.4g}] N, as the file's")
PY
[ -s regionLoads.png ] || fail "no regionLoads.png"
pass "swimPlotRegionLoads: plot written, extremes those of the file"
