#!/usr/bin/env bash
# The 3D robotic fish at f = 3 Hz in still water from rest, with the
# tutorial's own settings, to t = 0.2 s: with linearUpwind for k and epsilon
# this run blew up in one step at t = 0.149 s (epsilon undershot to about
# zero in one cell of the overlap and nut = Cmu k^2/epsilon jumped from
# 1e-4 to 1e7 m^2/s; robotFish3D README, "Schemes"); with the fin's surface
# cells holes (the default) and acceptors among a stencil's face neighbours,
# a fringe acceptor took 0.24 of a background acceptor's nut = Cmu k^2/epsilon
# with its interpolated epsilon at epsilonMin: 9.6e5 m^2/s (doc/overset.md,
# "Surface holes on the robot fish"). The eddy viscosity of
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
# the Courant number field Co of every step, then the ranges of nut and Co
setEntry system/controlDict functions/Courant \
    "{ type CourantNo; libs (fieldFunctionObjects); writeControl writeTime; }"
setEntry system/controlDict functions/nutRange \
    "{ type fieldMinMax; libs (fieldFunctionObjects); fields (nut); mode magnitude; }"
setEntry system/controlDict functions/CoRange \
    "{ type fieldMinMax; libs (fieldFunctionObjects); fields (Co); mode magnitude; }"
solver=$(foamDictionary -entry application -value system/controlDict)
run "$solver"

maxCo=$(foamDictionary -entry maxCo -value system/controlDict)
"$SWIMFOAM_PYTHON" - "$endTime" "$maxCo" <<'PY' || fail "3 Hz run"
import sys, numpy as np, swimfoam
from swimfoam.kinematics import envelope_at_tail
end, maxCo = float(sys.argv[1]), float(sys.argv[2])
body = swimfoam.read_table("postProcessing/swimmerMotion/0/body.dat")
t, a = body["time"], body["acceleration"]
nut = swimfoam.read_field_min_max("postProcessing/nutRange/0/fieldMinMax.dat")["nut"]
co = swimfoam.read_field_min_max("postProcessing/CoRange/0/fieldMinMax.dat")["Co"]["max"]
# the case's own kinematics: f, BL and the envelope a(x) = sum c_k x^k at
# the tail (x = 1), in BL
f = swimfoam.scalar("constant/caseSettings", "frequency")
kin = "constant/dynamicMeshDict"
L = swimfoam.scalar(kin, "swimmerMotionCoeffs/kinematics/length")
envelope = swimfoam.value(kin, "swimmerMotionCoeffs/kinematics/envelope")
tailAmplitude = L*envelope_at_tail(envelope)
assert abs(f - 3) < 1e-12 and tailAmplitude > 0, (f, envelope)
nutBound = 2*np.pi*f*tailAmplitude*L
tailAcceleration = (2*np.pi*f)**2*tailAmplitude
print(f"{len(t)} steps to t = {t[-1]:.4f} s; max Courant {co.max():.3f} (maxCo {maxCo:g}); "
      f"max nut {nut['max'].max():.3e} m^2/s (bound {nutBound:.3f}); "
      f"max |a| {np.abs(a).max():.3f} m/s^2 (bound {tailAcceleration:.2f})")
assert t[-1] >= end - 1e-9, "the run stopped early"
assert np.isfinite(body.array()).all()
assert nut['max'].max() < nutBound, "eddy viscosity beyond what the flow can carry"
assert co.max() <= 1.2*maxCo, "Courant number above the time step's control"
assert np.abs(a).max() < tailAcceleration, "surge acceleration beyond the tail's"
PY
pass "3 Hz from rest past t = 0.149 s: nut, Courant number and body bounded"
