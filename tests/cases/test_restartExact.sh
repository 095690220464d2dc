#!/usr/bin/env bash
# A restart continues the uninterrupted run exactly, from any written time:
# the self-propelled carangiform2D (overset, surge body, background
# following, swimmingPerformance) at f = 10 Hz with its start-up ramp over
# the first period (0.1 s) and an adjustable time step, written every
# 0.03 s. Converged linear solvers; every body.dat row of each restart (a
# few steps) against the uninterrupted run's, to 1e-10 of the column's
# largest magnitude (measured: 0 in the first step after every restart, at
# most 5e-11 a few steps on, where the converged solvers' round-off grows;
# before the time steps were kept at full precision and the overset mask
# got its old time: 2.7e-10 (restart at 0.03) to 3.3e-3 (at 0.15, 1.4 % in
# the first step's force)):
#  (a) serial, binary with writePrecision 8 as shipped: restarts at 0.03,
#      0.06, 0.09 (in the ramp), 0.12 and 0.15 (second period);
#  (b) 2 ranks, binary: restarts at 0.03 (no period averaged yet by
#      swimPerf) and 0.06;
#  (c) serial, ascii with writePrecision 17: restart at 0.03;
#  (d) the last step of a run that does not end on a write time is in
#      body.dat;
#  (e) 2 ranks: an error in rank 1's own averaging state (each rank reading
#      its own files) is printed by rank 1, naming its file.
# A restart ends at its own end time, which swimmingPerformance's time step
# control lands on (the last one or two steps shortened, endTimeStep): those
# landing steps are not the uninterrupted run's and are left out of (a)-(c).
. "$(dirname "$0")/lib/common.sh"
tutorial="$SWIM_TOP/tutorials/selfPropelled/carangiform2D"
f=10
interval=0.03
restarts="0.03 0.06 0.09 0.12 0.15"
span=0.01              # each restart runs this long (5-7 steps)

freshCase "$tutorial" restartExact
./Allrun -meshOnly > log.Allrun 2>&1 || { tail log.Allrun; fail "mesh generation"; }
solver=$(foamDictionary -entry application -value system/controlDict)
setControl "endTime 0.17" "maxDeltaT 0.004" "writeInterval $interval" \
           "startFrom latestTime"
setEntry constant/dynamicMeshDict swimmerMotionCoeffs/kinematics/frequency $f
setEntry constant/dynamicMeshDict swimmerMotionCoeffs/kinematics/ramp/duration 0.1
convergedSolvers 1e-12
[ "$(foamDictionary -entry writeFormat -value system/controlDict)" = binary ] \
    || fail "the tutorial no longer writes binary"
rm -rf "$WORK/restartExactParallel" "$WORK/restartExactAscii"
cp -r . "$WORK/restartExactParallel"
cp -r . "$WORK/restartExactAscii"

# restartFrom DIR TIME [-parallel] : a copy of the case in DIR restarted
# from TIME for $span, in DIR.TIME
restartFrom() {
    local dir=$1 t=$2 p
    rm -rf "$dir.$t"
    mkdir "$dir.$t"
    cp -r "$dir/system" "$dir/constant" "$dir.$t"
    if [ "${3:-}" = -parallel ]; then
        for p in "$dir"/processor*; do
            mkdir "$dir.$t/${p##*/}"
            cp -r "$p/constant" "$p/$t" "$dir.$t/${p##*/}"
        done
    else
        cp -r "$dir/0" "$dir/$t" "$dir.$t"
    fi
    (
        cd "$dir.$t"
        setControl "endTime $(python3 -c "print($t + $span)")"
        if [ "${3:-}" = -parallel ]; then
            mpirun -np 2 "$solver" -parallel > log.restart 2>&1 \
                || { tail -30 log.restart >&2; fail "restart from $t on 2 ranks (see $PWD/log.restart)"; }
        else
            "$solver" > log.restart 2>&1 \
                || { tail -30 log.restart >&2; fail "restart from $t (see $PWD/log.restart)"; }
        fi
    )
}

# compareRestart DIR TIME... : the restarts' body.dat rows against DIR's
compareRestart() {
    local dir=$1; shift
    "$SWIMFOAM_PYTHON" - "$dir" "$@" <<'PY' || fail "a restart of $dir differs"
import sys, numpy as np, swimfoam
base = sys.argv[1]
cols = ("position", "speed", "acceleration", "Fpressure", "Fviscous", "F")
a = swimfoam.read_table(f"{base}/postProcessing/swimmerMotion/0/body.dat")
for t in sys.argv[2:]:
    b = swimfoam.read_table(f"{base}.{t}/postProcessing/swimmerMotion/{t}/body.dat")
    # the last two rows: steps shortened to land on the restart's end time
    b = {c: b[c][:-2] for c in ("time",) + cols}
    assert len(b["time"]) >= 2, f"restart from {t}: fewer than 2 steps before the landing"
    idx = [int(np.argmin(np.abs(a["time"] - tb))) for tb in b["time"]]
    dt = np.abs(a["time"][idx] - b["time"]).max()
    d = max(np.abs(a[c][idx] - b[c]).max()/np.abs(a[c]).max() for c in cols)
    print(f"restart from {t}: {len(idx)} rows, times to {dt:.1e} s, "
          f"largest difference {d:.1e} (of the column's largest magnitude)")
    assert dt <= 1e-12*float(t) and d <= 1e-10, (t, dt, d)
PY
}

# lastRows DIR TIME... : each restart ends at its end time, which is no
# write time: body.dat has a row for every step, the last one included, as
# swimPerf's table (written by the function object at every step, the
# last one at the end of the run)
lastRows() {
    local dir=$1; shift
    "$SWIMFOAM_PYTHON" - "$dir" "$@" <<'PY' || fail "steps missing from body.dat"
import sys, numpy as np, swimfoam
base = sys.argv[1]
for t in sys.argv[2:]:
    case = f"{base}.{t}"
    perf = swimfoam.read_table(f"{case}/postProcessing/swimPerf/{t}/swimmingPerformance.dat")
    b = swimfoam.read_table(f"{case}/postProcessing/swimmerMotion/{t}/body.dat")
    print(f"restart from {t}: swimPerf {len(perf['time'])} steps to "
          f"t = {perf['time'][-1]:.12g}, body.dat {len(b['time'])} rows to "
          f"t = {b['time'][-1]:.12g}")
    assert len(b["time"]) == len(perf["time"]), (t, len(perf["time"]), len(b["time"]))
    # swimPerf writes its times with 8 digits
    assert np.abs(b["time"] - perf["time"]).max() <= 1e-7*float(t)
PY
}

# (a) serial, binary
run "$solver"
for t in $restarts; do
    [ -d "$t" ] || fail "no time $t written"
    restartFrom "$PWD" "$t"
done
compareRestart "$PWD" $restarts
pass "serial, binary: restarts at $restarts continue the run exactly"

lastRows "$PWD" $restarts
pass "serial: every step of a run that ends between write times is in body.dat"

# (b) 2 ranks, binary
cd "$WORK/restartExactParallel"
setControl "endTime 0.08"
runDecomposed "$solver"
for t in 0.03 0.06; do
    restartFrom "$PWD" "$t" -parallel
done
compareRestart "$PWD" 0.03 0.06
pass "2 ranks, binary: restarts at 0.03 and 0.06 continue the run exactly"


# (c) serial, ascii at full precision
cd "$WORK/restartExactAscii"
setControl "endTime 0.05" "writeFormat ascii" "writePrecision 17"
run "$solver"
restartFrom "$PWD" 0.03
compareRestart "$PWD" 0.03
pass "serial, ascii: the restart at 0.03 continues the run exactly"

# (e) rank 1's state without an entry: the ascii run's time 0.03 decomposed
# on 2 ranks (an ascii state, which foamDictionary edits; v1912's cannot
# read a binary one); v1912 prints a function object's construction error
# on the master only
rankError="$WORK/restartExactRankError"
rm -rf "$rankError"
mkdir "$rankError"
cp -r system constant 0.03 "$rankError"
(
    cd "$rankError"
    run decomposePar -time 0.03
    setControl "OptimisationSwitches { fileModificationChecking timeStamp; }"
    state=processor1/0.03/uniform/swimmingPerformance/swimPerf
    foamDictionary "$state" -entry cycleEnds -remove > /dev/null \
        || fail "cannot remove cycleEnds from $state"
    if mpirun -np 2 "$solver" -parallel > log.rankError 2>&1; then
        fail "a restart with a broken state on rank 1 ran"
    fi
    # Not anchored at the line's start: the master's stdout and rank 1's
    # stderr share the log, so rank 1's line may follow a partial line
    grep -q "\[1\] --> error on processor 1" log.rankError \
        || { tail -40 log.rankError; fail "rank 1's error is not shown"; }
    grep -q "\[1\] .*'cycleEnds' .*$state" log.rankError \
        || { tail -20 log.rankError; fail "rank 1's error does not name cycleEnds and its file"; }
)
pass "2 ranks: rank 1's own error is printed, naming its file"
