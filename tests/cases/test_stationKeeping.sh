#!/usr/bin/env bash
# The station-keeping controller on the pair tutorial (schools/
# carangiformPair2D) in line, 24 fixed steps from rest: the follower
# (stationKeeping on its frequency) holds a gap to the leader shorter than
# the initial 2 m, so it beats faster than f0, then (the commanded gap a
# table stepped at step 12, as control/carangiformStation's) a longer one,
# so it beats slower; each decision's frequency
# (the follower's control.dat) is the PI law's for the gap recomputed here
# from both swimmers' body.dat and the kinematics origins; a leader that is
# not in the school, the swimmer itself and a mesh of one swimmer stop the
# run naming the keyword; a restart from the middle continues the
# controller's state.
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/pairCase.sh"
steps=24
coeffs=constant/dynamicMeshDict
follower=swimmerMotionCoeffs/swimmers/follower

prepare inLine stationKeeping
setControl "endTime $("$SWIMFOAM_PYTHON" -c "print($steps*$dt)")" "writeInterval $((steps/2))" \
           "startFrom latestTime"
setEntry $coeffs swimmerMotionCoeffs/writePrecision 17
gapTable="(0 1.9) (0.0575 1.9) (0.0625 2.1) (1 2.1)"
setEntry $coeffs $follower/controller \
    "{ type stationKeeping; leader leader; gap table ($gapTable); input frequency; kp 2; ki 4; min 0.5; max 3; }"
for variant in Unknown Itself; do
    rm -rf "$WORK/stationKeeping$variant"
    cp -r . "$WORK/stationKeeping$variant"
done
run overPimpleDyMFoam

"$SWIMFOAM_PYTHON" - "$steps" "$gapTable" <<'PY' || fail "stationKeeping decisions"
import sys, numpy as np, swimfoam
steps = int(sys.argv[1])
# the commanded gap, the table's linear interpolation
table = np.array([float(v) for v in sys.argv[2].replace("(", " ").replace(")", " ").split()]).reshape(-1, 2)
target = lambda time: float(np.interp(time, table[:, 0], table[:, 1]))
dmd = "constant/dynamicMeshDict"
c = swimfoam.Dictionary(dmd, "swimmerMotionCoeffs/swimmers/follower/controller")
kp, ki, lo, hi = (c.scalar(k) for k in ("kp", "ki", "min", "max"))
kin = lambda s: f"swimmerMotionCoeffs/swimmers/{s}/kinematics/"
f0 = swimfoam.scalar(dmd, kin("follower") + "frequency")
origin = {s: np.array(swimfoam.vector(dmd, kin(s) + "origin")) for s in ("leader", "follower")}
# both swim head first along -longitudinal (the body's default direction)
e = -np.array(swimfoam.vector(dmd, kin("follower") + "longitudinal"))
body = {s: swimfoam.body_history(".", s) for s in origin}
rows = swimfoam.read_table("postProcessing/swimmerMotion/follower/0/control.dat")
t, fT = rows["time"], rows["targetFrequency"]

def where(s, time):
    # the snout carried by the surge body: origin + position e (0 at the start)
    b = body[s]
    i = np.flatnonzero(np.abs(b["time"] - time) < 1e-12)
    return origin[s] + (b["position"][i[0]] if len(i) else 0.0)*e

# the PI law (piLoop's): u = clamp(f0 + kp e + I), then I += ki e dt (the
# time since the last decision) unless u is held at a limit by e
integral, worst, gaps = 0.0, 0.0, []
for i in range(len(t)):
    gap = float((where("leader", t[i]) - where("follower", t[i])) @ e)
    err = gap - target(t[i])
    unclamped = f0 + kp*err + integral
    u = min(max(unclamped, lo), hi)
    if not ((unclamped > hi and err > 0) or (unclamped < lo and err < 0)):
        integral += ki*err*(t[i] - t[i - 1] if i else 0.0)
    worst = max(worst, abs(u - fT[i]))
    gaps.append(gap)
print(f"{len(t)} decisions, t = {t[0]:g} to {t[-1]:g} s: gap {min(gaps):.6f} to {max(gaps):.6f} m "
      f"(target 1.9 then 2.1), target frequency {fT.min():.6g} to {fT.max():.6g} Hz (f0 = {f0:g}), "
      f"largest difference from the PI law {worst:.1e} Hz")
assert len(t) == steps and abs(gaps[0] - 2) < 1e-15
assert (fT[t < 0.0575] > f0).all() and (fT[t > 0.0625] < f0).all() and fT.max() < hi
assert worst < 1e-10
PY
pass "the follower's frequency is the PI law's for the gap to the leader"

# a restart from the middle: the follower's controller state (the integral
# of the gap error, the last decision) as in the uninterrupted run
end=$(ls -d 0.[0-9]* | sort -g | tail -1)
cp "$end/uniform/swimmerControlState_follower" "$WORK/stationKeeping.state"
rm -rf "$end"
LOGSUFFIX=.restart run overPimpleDyMFoam
"$SWIMFOAM_PYTHON" - "$end/uniform/swimmerControlState_follower" "$WORK/stationKeeping.state" <<'PY' \
    || fail "stationKeeping restart"
import sys, swimfoam
keys = ["lastDecision", "controller/integral"]
a = [swimfoam.scalar(sys.argv[1], k) for k in keys]
b = [swimfoam.scalar(sys.argv[2], k) for k in keys]
d = [abs(x - y)/max(abs(y), 1e-300) for x, y in zip(a, b)]
print("restart vs straight: " + ", ".join(f"{k} {x:.17g} ({e:.1e})" for k, x, e in zip(keys, a, d)))
# the flow's restart round-off (test_carangiformPair2DInLine: 1e-11)
assert d[0] < 1e-13 and d[1] < 1e-10
PY
pass "a restart continues the follower's controller state"

# expectError CASE TEXT : the run of CASE stops with TEXT in its log
expectError() {
    cd "$WORK/$1"
    if overPimpleDyMFoam > log.overPimpleDyMFoam 2>&1; then fail "$1: the run did not stop"; fi
    grep -q "$2" log.overPimpleDyMFoam || { tail -20 log.overPimpleDyMFoam >&2; fail "$1: no '$2'"; }
    grep -q "Keyword 'leader' in dictionary" log.overPimpleDyMFoam || fail "$1: the keyword is not named"
}
cd "$WORK/stationKeepingUnknown"
setEntry $coeffs $follower/controller/leader shark
expectError stationKeepingUnknown "is 'shark': no swimmer of that name in the school"
cd "$WORK/stationKeepingItself"
setEntry $coeffs $follower/controller/leader follower
expectError stationKeepingItself "the swimmer itself"
# one swimmer: the controlled single swimmer (control/carangiformSpeed)
freshCase "$SWIM_TOP/tutorials/control/carangiformSpeed" stationKeepingAlone
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "one swimmer: mesh generation"; }
setEntry $coeffs swimmerMotionCoeffs/controller \
    "{ type stationKeeping; leader leader; gap 1.9; kp 2; ki 4; min 0.5; max 3; }"
expectError stationKeepingAlone "mesh has one swimmer"
pass "unknown leader, the swimmer itself and a one-swimmer mesh are named errors"
