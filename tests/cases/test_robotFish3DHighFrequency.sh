#!/usr/bin/env bash
# The 3D robotic fish at f = 3 Hz in still water from rest, with the
# tutorial's own settings, to t = 0.2 s: with linearUpwind for k and epsilon
# this run blew up in one step at t = 0.149 s (epsilon undershot to about
# zero in one cell of the overlap and nut = Cmu k^2/epsilon jumped from
# 1e-4 to 1e7 m^2/s; robotFish3D README, "Schemes"). The eddy viscosity of
# every step must stay below what the flow can carry, the tail's velocity
# amplitude times the body length; the Courant number at the time step's
# control (maxCo, within its 20 % growth a step); the body's acceleration
# below the ramped tail's lateral acceleration.
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/selfPropelled/robotFish3D"
endTime=0.2

freshCase "$tutorial" robotFish3DHighFrequency
./Allclean > /dev/null
./Allrun -meshOnly -frequency 3 -periods 1 > log.Allrun 2>&1 \
    || { tail log.Allrun; fail "mesh generation"; }

setControl "endTime $endTime" "writeInterval $endTime"
foamDictionary system/controlDict -entry functions/nutRange -set \
    "{ type fieldMinMax; libs (fieldFunctionObjects); fields (nut); mode magnitude; }" \
    > /dev/null || fail "cannot add the nut range function object"
solver=$(foamDictionary -entry application -value system/controlDict)
run "$solver"

maxCo=$(foamDictionary -entry maxCo -value system/controlDict)
"$SWIMFOAM_PYTHON" - "$endTime" "$maxCo" <<'PY' || fail "3 Hz run"
import re, subprocess, sys, numpy as np, swimfoam
end, maxCo = float(sys.argv[1]), float(sys.argv[2])
log = open("log.overPimpleDyMFoam").read()
co = np.array([float(c) for c in
               re.findall(r"^Courant Number mean: \S+ max: (\S+)", log, re.M)])
body = swimfoam.read_table("postProcessing/swimmerMotion/0/body.dat")
t, a = body["time"], body["acceleration"]
# fieldMinMax's columns are tab-separated and named in its last header line
lines = open("postProcessing/nutRange/0/fieldMinMax.dat").read().splitlines()
names = [c.strip() for c in lines[1].lstrip("#").split("\t")]
nut = np.array([[float(c[names.index("Time")]), float(c[names.index("max")])]
                for c in (l.split("\t") for l in lines if not l.startswith("#"))])
# the case's own kinematics: f, BL and the envelope a(x) = sum c_k x^k at
# the tail (x = 1), in BL
f = swimfoam.scalar("constant/caseSettings", "frequency")
kin = "constant/dynamicMeshDict"
L = swimfoam.scalar(kin, "swimmerMotionCoeffs/kinematics/length")
envelope = subprocess.run(["foamDictionary", "-entry",
                           "swimmerMotionCoeffs/kinematics/envelope", "-value", kin],
                          capture_output=True, text=True, check=True).stdout
tailAmplitude = L*sum(float(c) for c, _ in re.findall(r"\(\s*(\S+)\s+(\S+)\s*\)", envelope))
assert abs(f - 3) < 1e-12 and tailAmplitude > 0, (f, envelope)
nutBound = 2*np.pi*f*tailAmplitude*L
tailAcceleration = (2*np.pi*f)**2*tailAmplitude
print(f"{len(t)} steps to t = {t[-1]:.4f} s; max Courant {co.max():.3f} (maxCo {maxCo:g}); "
      f"max nut {nut[:, 1].max():.3e} m^2/s (bound {nutBound:.3f}); "
      f"max |a| {np.abs(a).max():.3f} m/s^2 (bound {tailAcceleration:.2f})")
assert t[-1] >= end - 1e-9, "the run stopped early"
assert np.isfinite(body.array()).all()
assert nut[:, 1].max() < nutBound, "eddy viscosity beyond what the flow can carry"
assert co.max() <= 1.2*maxCo, "Courant number above the time step's control"
assert np.abs(a).max() < tailAcceleration, "surge acceleration beyond the tail's"
PY
pass "3 Hz from rest past t = 0.149 s: nut, Courant number and body bounded"
