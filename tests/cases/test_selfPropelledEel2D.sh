#!/usr/bin/env bash
# The validation case selfPropelledEel2D (Carling's anguilliform swimmer, free
# in surge, on an overset C-grid) for a few fixed time steps with a short
# start-up ramp: forces and body state stay finite; the C-grid's points equal
# the closed-form travellingWave displacement with Carling's envelope plus
# the body's surge displacement, to round-off; the moved mesh passes
# checkMesh; 2 ranks give the same points and the same body velocity and
# forces within the overset tolerance.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/validation/selfPropelledEel2D"
steps=20
dt=0.005

freshCase "$tutorial" selfPropelledEel2D
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
solver=$(foamDictionary -entry application -value system/controlDict)
setControl "adjustTimeStep no" "deltaT $dt" "endTime $("$SWIMFOAM_PYTHON" -c "print($steps*$dt)")" \
           "writeControl timeStep" "writeInterval $((steps/2))" "writePrecision 17"
# The wave at full amplitude after ten steps (the case ramps over a period)
foamDictionary constant/dynamicMeshDict \
    -entry swimmerMotionCoeffs/kinematics/ramp/duration -set 0.05 > /dev/null
rm -rf "$WORK/selfPropelledEel2DParallel"
cp -r . "$WORK/selfPropelledEel2DParallel"
run "$solver"

end=$(ls -d 0.[0-9]* | sort -g | tail -1)
"$SWIMFOAM_PYTHON" - "$end" <<'PY' || fail "body state, forces or points wrong"
import sys, numpy as np, foamio, swimfoam
end = sys.argv[1]
rows = swimfoam.read_table("postProcessing/swimmerMotion/0/body.dat")
perf = swimfoam.read_table("postProcessing/swimPerf/0/swimmingPerformance.dat")
# every column but the coefficients CT, CD, CF (nan at rest: q = 0)
signals = [n for n in perf.names if n not in ("CT", "CD", "CF")]
assert np.isfinite(rows.array()).all() and np.isfinite(perf.array(*signals)).all(), "non-finite output"
t, x, u = rows["time"], rows["position"], rows["speed"]
print(f"{len(t)} rows; t = {t[-1]:g}: position {x[-1]:.3e} m, speed {u[-1]:.3e} m/s; "
      f"|net force| <= {np.abs(perf['F']).max():.3e} N, |lateral| <= {np.abs(perf['Flat']).max():.3e} N")
assert len(t) == 20 and x[-1] > 0 and u[-1] > 0    # head first once the wave runs
time, pos = (swimfoam.scalar(f"{end}/uniform/swimmerBodyState", k)
             for k in ("time", "position"))
# Closed form: lateralShift of the Carling wave (xi clamped to the body),
# a(xi) = 1/264 + (4/33) xi, lambda = L = 1, f = 1, cosine ramp over 0.05 s;
# the C-grid carried by the surge displacement, -position along x
X = foamio.read_vector_list("constant/polyMesh/points")
P = foamio.read_vector_list(f"{end}/polyMesh/points")
moved = np.abs(P - X).max(axis=1) > 0
xi = np.clip(X[:, 0], 0, 1)
# the envelope's coefficients as the case holds them (foamDictionary, which
# set the ramp above, rewrote the dictionary with 6 digits)
envelope = swimfoam.value("constant/dynamicMeshDict",
                          "swimmerMotionCoeffs/kinematics/envelope")
words = envelope.replace("(", " ").replace(")", " ").split()
assert words[0] == "polynomial" and words[2::2] == ["0", "1"], envelope
c = [float(words[1]), float(words[3])]
assert abs(c[0] - 1/264) < 1e-6 and abs(c[1] - 4/33) < 1e-6, c
a = c[0] + c[1]*xi
r = 1.0 if time >= 0.05 else 0.5*(1 - np.cos(np.pi*time/0.05))
h = a*np.sin(2*np.pi*xi - 2*np.pi*time)*r
ey = np.abs(P[moved, 1] - (X[moved, 1] + h[moved])).max()
ex = np.abs(P[moved, 0] - (X[moved, 0] - pos)).max()
ez = np.abs(P[:, 2] - X[:, 2]).max()
print(f"t = {time:g}: {moved.sum()} moved points; max |y - closed form| {ey:.1e}, "
      f"|x - (X - position)| {ex:.1e}, |dz| {ez:.1e}")
# the moved points are the C-grid's, nothing else: all but blockMesh's
background = int(open("log.blockMesh").read().split("nPoints:")[1].split()[0])
assert moved.sum() == len(X) - background, (moved.sum(), len(X) - background)
assert ey < 1e-12 and ex < 1e-12 and ez < 1e-15
PY
pass "body state and forces finite; C-grid = closed-form Carling wave + surge displacement"

run checkMesh -latestTime
grep -q "Mesh OK" log.checkMesh || fail "moved mesh fails checkMesh (see $PWD/log.checkMesh)"
pass "moved mesh at $end passes checkMesh"

cd "$WORK/selfPropelledEel2DParallel"
runDecomposed "$solver"
run reconstructPar -latestTime
"$SWIMFOAM_PYTHON" - "$WORK/selfPropelledEel2D" "$end" <<'PY' \
    || fail "decomposed run differs from serial"
import sys, numpy as np, foamio, swimfoam
serial, end = sys.argv[1], sys.argv[2]
s = swimfoam.read_table(serial + "/postProcessing/swimmerMotion/0/body.dat")
p = swimfoam.read_table("postProcessing/swimmerMotion/0/body.dat")
assert s.array().shape == p.array().shape, (s.array().shape, p.array().shape)
rel = lambda k: np.abs(p[k] - s[k]).max()/np.abs(s[k]).max()
du, dF = rel("speed"), rel("F")
ps = swimfoam.read_table(serial + "/postProcessing/swimPerf/0/swimmingPerformance.dat")
pp = swimfoam.read_table("postProcessing/swimPerf/0/swimmingPerformance.dat")
dL = np.abs(pp["Flat"] - ps["Flat"]).max()/np.abs(ps["Flat"]).max()
dx = np.abs(foamio.read_vector_list(f"{end}/polyMesh/points")
            - foamio.read_vector_list(f"{serial}/{end}/polyMesh/points")).max()
print(f"serial vs 2 ranks: body velocity {du:.1e}, forward force {dF:.1e}, "
      f"lateral force {dL:.1e} (relative to the largest); points {dx:.1e}")
# v1912's overset stencil picks donors per processor and the decomposition
# cuts through the body: measured 7.7e-4 in the body velocity, 6.2e-3 in
# the forward force (its hole-switching spikes in the brutal 0.05 s ramp),
# 1.3e-3 in the lateral force; the points differ by the body position's
# difference (2.7e-6 m)
assert du < 2e-3 and dF < 1e-2 and dL < 3e-3 and dx < 1e-5
PY
pass "2 ranks: body velocity, forces and points match serial"
