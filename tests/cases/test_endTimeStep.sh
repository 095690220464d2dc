#!/usr/bin/env bash
# An adjustable-step run ends exactly on its end time, so the kinematic
# period ending there completes (swimmingPerformance's endTimeStep): the
# heaving foil (T = 0.5 s) to endTime 1 with steps capped at 0.0126 s would
# stop at 79 x 0.0126 = 0.9954 s (v1912 stops within half a step of the end)
# with one period complete; with the landing step it takes 78 steps of
# 0.0126 s and two of (1 - 78 x 0.0126)/2 = 0.0086 s, ends at t = 1 and
# completes both periods, the second [0.5, 1].
. "$(dirname "$0")/lib/common.sh"
start=$SECONDS

freshCase "$SWIM_TOP/tests/cases/heaveBox" endTimeStep
setControl "adjustTimeStep yes" "maxCo 100" "maxDeltaT 0.0126" \
    "deltaT 0.0126" "writeInterval 1000"
run blockMesh
run topoSet
run pimpleFoam
"$SWIMFOAM_PYTHON" - <<'PY' || fail "the run does not end on its end time"
import numpy as np
import swimfoam

s = swimfoam.read_table("postProcessing/swimPerf/0/swimmingPerformance.dat")
c = swimfoam.read_table("postProcessing/swimPerf/0/cycles.dat")
t = s["time"]
dt = np.diff(t)
expected = np.r_[np.full(78, 0.0126), np.full(2, (1 - 78*0.0126)/2)]
print(f"{len(dt)} steps, last time {t[-1]!r}, last steps {dt[-3:]},"
      f" cycles {list(c['cycle'])} ending {list(c['tEnd'])}")
assert len(dt) == 80, len(dt)
assert np.abs(dt - expected).max() < 1e-12, np.abs(dt - expected).max()
assert abs(t[-1] - 1) < 1e-12
assert list(c["cycle"]) == [0, 1]
assert abs(c["tStart"][1] - 0.5) < 1e-12 and abs(c["tEnd"][1] - 1) < 1e-12
PY
pass "80 steps, the last two 0.0086 s, end at t = 1 with the period [0.5, 1] complete ($((SECONDS - start)) s)"
