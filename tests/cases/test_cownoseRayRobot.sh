#!/usr/bin/env bash
#------------------------------------------------------------------------------
# swimFoam case test: tutorials/robot/cownoseRayRobot (swimMechanism on the
# selfPropelled/cownoseRay tutorial's kinematics).
#
# Checked against expectations computed here, independently of swimMechanism:
#   - every chain's lengths add up to the span, 0.29 m (seed 003 Eq. 8);
#   - the drive phase shifts between the mechanisms are those of the
#     travelling wave, -Phi (xi_k - xi_0), Phi = 2 pi Nc/Lc = 2 pi 0.3103/0.45
#     rad/m: -31.030 deg (central) and -62.060 deg (back);
#   - the Eq. 9 sum S of mechanisms.dat equals sum_k |A_k - A~_k|/span^2
#     recomputed with numpy from the written shapes (fin sections and chain
#     joints, trapezoidal areas), and so does the enclosed area (to the
#     accuracy of swimMechanism's 200-interval rule);
#   - the four-bar's alpha follows X sin(psi) within 1 % of X, and the
#     written four-bar table has the reported largest error;
#   - swimMotorControl: the slowest closed-loop eigenvalue it prints equals
#     numpy's for the 18x18 matrix of seed 003 Eq. 11 with the seed's gains
#     and the dictionary's servo (assembled here); the across-fin phase
#     errors of the forward gait (the fins' loads are equal, so the pairs
#     see no load difference) decay at its real part (envelopes 3-4.5 s and
#     6-7.5 s, within 15 %); the left-turn gait's steady right-fin errors
#     are below 2 deg;
#   - bad input is fatal and names the keyword.
#------------------------------------------------------------------------------
. "$(dirname "$0")/lib/common.sh"

command -v swimMechanism >/dev/null \
    || fail "swimMechanism is not on PATH ($SWIMFOAM_APPBIN): build first"

freshCase "$SWIM_TOP/tutorials/robot/cownoseRayRobot" cownoseRayRobot
# The tutorial copies the ray's kinematics from its sibling tutorial
mkdir -p "$WORK/selfPropelled/cownoseRay/constant"
cp "$SWIM_TOP/tutorials/selfPropelled/cownoseRay/constant/dynamicMeshDict" \
    "$WORK/selfPropelled/cownoseRay/constant/"
mkdir -p "$WORK/robot"
rm -rf "$WORK/robot/cownoseRayRobot"
mv "$WORK/cownoseRayRobot" "$WORK/robot/"
cd "$WORK/robot/cownoseRayRobot"

./Allclean
./Allrun > log.Allrun 2>&1 || { tail -30 log.Allrun >&2; fail "Allrun"; }
[ -s mechanismShapes.png ] && [ -s fourBar.png ] || fail "figures missing"

"$SWIMFOAM_PYTHON" - <<'PY' || fail "see the messages above"
import math, sys
import numpy as np

out = "postProcessing/swimMechanism/"
span = 0.29
Phi = 2*math.pi*0.3103/0.45
bad = []
rows = [l.split() for l in open(out + "mechanisms.dat") if not l.startswith("#")]
xi0 = float(rows[0][1])
for r in rows:
    name, xi, links = r[0], float(r[1]), int(r[2])
    L = [float(x) for x in r[3:6]]
    X, shift = float(r[8]), float(r[10])
    S, enclosed, fbMax = float(r[11]), float(r[13]), float(r[21])
    if abs(sum(L) - span) > 1e-9:
        bad.append(f"{name}: lengths {L} add up to {sum(L)}, not {span}")
    expected = math.degrees(math.remainder(-Phi*(xi - xi0), 2*math.pi))
    if abs(shift - expected) > 1e-6:
        bad.append(f"{name}: phase shift {shift} deg, expected {expected}")

    d = np.loadtxt(out + f"shapes_{name}.dat")
    Ssum = 0.0
    encl = 0.0
    for k in np.unique(d[:, 0]):
        fin = d[(d[:, 0] == k) & (d[:, 2] == 0)]
        ch = d[(d[:, 0] == k) & (d[:, 2] == 1)]
        if len(ch) != links + 1:
            bad.append(f"{name}: {len(ch)} joints, expected {links + 1}")
        area = lambda P: np.sum(0.5*(P[1:, 5] + P[:-1, 5])*np.diff(P[:, 4]))
        Ssum += abs(area(fin) - area(ch))
        hEnd = min(fin[-1, 4], ch[-1, 4])
        h = np.linspace(0, hEnd, 20001)
        gap = np.abs(np.interp(h, fin[:, 4], fin[:, 5]) - np.interp(h, ch[:, 4], ch[:, 5]))
        encl += np.sum(0.5*(gap[1:] + gap[:-1])*np.diff(h))
    # shapes are written with 10 digits
    if abs(Ssum/span**2 - S) > 1e-7*S:
        bad.append(f"{name}: Eq. 9 sum {S}, recomputed {Ssum/span**2}")
    # swimMechanism integrates on 200 intervals, here 20000
    if abs(encl - enclosed) > 1e-3*enclosed:
        bad.append(f"{name}: enclosed area {enclosed}, recomputed {encl}")

    fb = np.loadtxt(out + f"fourBar_{name}.dat")
    err = np.max(np.abs(fb[:, 2] - X*np.sin(np.radians(fb[:, 0]))))
    if err > 0.01*X:
        bad.append(f"{name}: four-bar error {err} deg > 1 % of X = {X} deg")
    if abs(err - fbMax) > 2e-3*X:
        bad.append(f"{name}: four-bar table error {err}, reported {fbMax}")
    print(f"{name}: L = {L} m, X = {X:.3f} deg, shift {shift:.3f} deg, "
          f"S = {S:.5g}, enclosed {enclosed:.4g} m^2, four-bar max {fbMax:.4f} deg")
if bad:
    print("\n".join(bad))
    sys.exit(1)
PY
pass "mechanism lengths, phase shifts, area errors and four-bar"

"$SWIMFOAM_PYTHON" - <<'PY' || fail "see the messages above"
import re, sys
import numpy as np

km, kf, kim, kif, tau = 0.98, 1.47, 2.23, 2.88, 0.05
def K(a, b):
    M = np.zeros((6, 6))
    for f in (0, 3):
        for i in range(3):
            for j in range(3):
                M[f + i, f + j] = -2*a - b if i == j else a
    for i, j in [(0, 3), (1, 4), (2, 5)]:
        M[i, j] = M[j, i] = -b
    return M
I = np.eye(6)
A = np.zeros((18, 18))
A[0:6, 6:12] = I
A[6:12, 0:6] = K(km, kf)/tau
A[6:12, 6:12] = -I/tau
A[6:12, 12:18] = I/tau
A[12:18, 0:6] = K(kim, kif)
ev = np.linalg.eigvals(A)
ev = ev[np.abs(ev) > 1e-6]
slow = ev[np.argmax(ev.real)]

log = open("log.swimMotorControl").read()
bad = []
m = re.search(r"Run forward.*?slowest closed-loop eigenvalue (\S+) [+-] (\S+) i", log, re.S)
if not m or abs(float(m.group(1)) - slow.real) > 1e-4 or abs(float(m.group(2)) - abs(slow.imag)) > 1e-4:
    bad.append(f"printed eigenvalue {m.groups() if m else None}, numpy {slow}")

d = np.loadtxt("postProcessing/swimMotorControl/forward.dat")
t = d[:, 0]
pairs = np.abs(d[:, 17:20]).max(axis=1)
env = lambda t0: pairs[(t >= t0) & (t < t0 + 1.5)].max()
rate = np.log(env(6)/env(3))/3
if abs(rate - slow.real) > 0.15*abs(slow.real):
    bad.append(f"across-fin errors decay at {rate} 1/s, linearised {slow.real}")

d = np.loadtxt("postProcessing/swimMotorControl/leftTurn.dat")
late = d[:, 0] >= 18
if np.abs(d[late, 13:15]).max() > 2:
    bad.append(f"left turn: right-fin errors {np.abs(d[late, 13:15]).max()} deg > 2 deg")
print(f"slowest eigenvalue {slow:.5f} 1/s; across-fin decay rate {rate:.4f} 1/s")
if bad:
    print("\n".join(bad))
    sys.exit(1)
PY
pass "motor control eigenvalue and phase-error decay"

expectFatal()   # pattern sed-expression
{
    cp system/swimMechanismDict system/swimMechanismDict.good
    sed -i "$2" system/swimMechanismDict
    if swimMechanism > log.fatal 2>&1; then
        fail "swimMechanism accepted bad input ($2)"
    fi
    grep -q "$1" log.fatal || { cat log.fatal >&2; fail "no '$1' in the error ($2)"; }
    mv system/swimMechanismDict.good system/swimMechanismDict
    pass "bad input stops: $1"
}
expectFatal "Keyword 'links'" 's/links 3;/links 4;/'
expectFatal "Keyword 'groundLength'" 's/groundLength    0.04;/groundLength    -0.04;/'
expectFatal "Keyword 'fin'" 's/^fin             right;/fin             middle;/'
expectFatal "Keyword 'samples'" 's/^samples         72;/samples         3;/'
expectFatal "errorMeasure" 's/^errorMeasure    enclosedArea;/errorMeasure    volume;/'

cp system/swimMotorControlDict system/swimMotorControlDict.good
sed -i 's/kpFins          1.47;/kpFins          -1.47;/' system/swimMotorControlDict
swimMotorControl > log.fatal 2>&1 && fail "swimMotorControl accepted kpFins -1.47"
grep -q "Keyword 'kpFins'" log.fatal || { cat log.fatal >&2; fail "no 'kpFins' in the error"; }
mv system/swimMotorControlDict.good system/swimMotorControlDict
pass "bad input stops: Keyword 'kpFins'"
