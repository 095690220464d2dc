# Shared functions of swimFoam's case tests (sourced by tests/cases/test_*.sh)
set -euo pipefail
SWIM_TOP="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
set +u
. "$SWIM_TOP/etc/bashrc"
set -u
# The tests may run as root (CI, containers): Open MPI refuses that unless told
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
WORK="${SWIMFOAM_TEST_WORK:-/tmp/swimFoamTests}"
mkdir -p "$WORK"
export PYTHONPATH="$SWIM_TOP/tests/cases/lib${PYTHONPATH:+:$PYTHONPATH}"

fail() { echo "FAIL: $*" >&2; exit 1; }
pass() { echo "ok: $*"; }

# run APP [args] : run an application in the current case, log to log.APP[.suffix]
run() {
    local app=$1; shift
    local logName="log.$app${LOGSUFFIX:-}"
    "$app" "$@" > "$logName" 2>&1 || { tail -30 "$logName" >&2; fail "$app $* (see $PWD/$logName)"; }
}

# freshCase SRC NAME : copy a case into the work dir and cd there
freshCase() {
    rm -rf "$WORK/$2"
    cp -r "$1" "$WORK/$2"
    cd "$WORK/$2"
}

# meshCells [CASE] : the cell count of a case's constant/polyMesh, from its
# owner list (every cell owns a face), read by the swimfoam package
meshCells() {
    "$SWIMFOAM_PYTHON" -c '
import sys
from swimfoam.fields import read_label_list
print(read_label_list(sys.argv[1] + "/constant/polyMesh/owner").max() + 1)' "${1:-.}" \
        || fail "cell count of ${1:-$PWD}/constant/polyMesh"
}

# setEntry FILE ENTRY VALUE : set (or add) one entry ("a/b/c") of an OpenFOAM
# dictionary with OpenFOAM's foamDictionary, never as text
setEntry() {
    foamDictionary "$1" -entry "$2" -set "$3" > /dev/null \
        || fail "cannot set $2 to $3 in $PWD/$1"
}

# headerIs FILE KEY VALUE : the FoamFile header of FILE (ASCII or binary)
# says KEY VALUE (swimfoam.read_header)
headerIs() {
    "$SWIMFOAM_PYTHON" -c 'import sys, swimfoam
sys.exit(swimfoam.read_header(sys.argv[1]).get(sys.argv[2]) != sys.argv[3])' "$@"
}

# setVariable FILE NAME VALUE : set an entry of a dictionary built on
# $variables (a blockMeshDict), its $NAME references and #directives kept as
# they are (foamDictionary -disableFunctionEntries: setEntry would write them
# out expanded with the old values)
setVariable() {
    local out
    out=$(foamDictionary "$1" -disableFunctionEntries -entry "$2" -set "$3" 2>&1) \
        || { echo "$out" >&2; fail "cannot set $2 to $3 in $PWD/$1"; }
}

# setControl "KEY VALUE" ... : set entries of the case's system/controlDict
setControl() {
    local e
    for e in "$@"; do
        setEntry system/controlDict "${e%% *}" "${e#* }"
    done
}

# convergedSolvers TOL [UENTRY] : p, pFinal, pcorr and U solved to the
# absolute tolerance TOL with no relative one (restart and decomposition
# comparisons to round-off); UENTRY the velocity solvers' entry of
# system/fvSolution, default U.* (a RANS case's may hold k and epsilon too)
convergedSolvers() {
    local e
    for e in p/tolerance:$1 p/relTol:0 pFinal/tolerance:$1 pFinal/relTol:0 \
             pcorr.\*/tolerance:$1 "${2:-U.*}/tolerance:$1"; do
        setEntry system/fvSolution "solvers/${e%%:*}" "${e#*:}"
    done
}

# simpleDecomposition N "(NX NY NZ)" : system/decomposeParDict for N ranks,
# method simple (Debian's scotch is a stub)
simpleDecomposition() {
    cat > system/decomposeParDict <<DICT
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $1;
method simple;
coeffs { n $2; }
DICT
}

# runDecomposed APP [ARGS] : decomposePar, then APP on the ranks of
# system/decomposeParDict, log in log.APP.parallel
runDecomposed() {
    local app=$1; shift
    run decomposePar
    local n
    n=$(foamDictionary -entry numberOfSubdomains -value system/decomposeParDict) \
        || fail "no numberOfSubdomains in $PWD/system/decomposeParDict"
    mpirun -np "$n" "$app" -parallel "$@" > "log.$app.parallel" 2>&1 \
        || { tail -30 "log.$app.parallel" >&2; fail "$app on $n ranks (see $PWD/log.$app.parallel)"; }
}

# compareWithSerial SERIAL PARALLEL COLUMN:TOL ... : the decomposed run's
# table (body.dat, ...) against the serial one's, row by row: for each
# column, the largest difference relative to the serial column's largest
# magnitude must stay below TOL (same shape, all finite)
compareWithSerial() {
    "$SWIMFOAM_PYTHON" "$SWIM_TOP/tests/cases/lib/compareRuns.py" "$@" \
        || fail "decomposed run differs from serial ($2 against $1)"
}

# stencilDecompositions APP BASE TIME [END] : swimOverset's stencil written at
# TIME by the current (serial) case against copies of the case BASE run with
# APP (to END if given) on 2 ranks (simple along x) and 3 ranks (along y):
# the same donors for every acceptor, by undecomposed cell index, and the
# same weights to 1e-12 (the case writes with writeStencil true)
stencilDecompositions() {
    local app=$1 base=$2 time=$3 end=${4:-} layout n
    for layout in "2 (2 1 1)" "3 (1 3 1)"; do
        n=${layout%% *}
        rm -rf "$base.np$n" && cp -r "$base" "$base.np$n"
        ( cd "$base.np$n"
          [ -z "$end" ] || setControl "endTime $end"
          foamDictionary system/decomposeParDict -entry numberOfSubdomains -set "$n" > /dev/null
          foamDictionary system/decomposeParDict -entry coeffs/n -set "${layout#* }" > /dev/null
          runDecomposed "$app" )
    done
    "$SWIMFOAM_PYTHON" - "$base" "$time" <<'PY' || fail "decomposed stencils differ from serial"
import sys, stencilio
base, time = sys.argv[1:3]
serial = stencilio.read_stencils(".", time)
for n in (2, 3):
    nAcc, differ, dw = stencilio.compare(serial, stencilio.read_stencils(f"{base}.np{n}", time))
    print(f"{n} ranks: {nAcc} acceptors, {len(differ)} with other donors, max weight difference {dw:.1e}")
    assert not differ and dw < 1e-12
PY
}

# checkPlanted CHECKER TREE: run a tree checker (a Python script printing
# FILE:LINE: problem) on a tree with planted problems: it must exit 1; its
# report is left in $checkerReport for expectReported
checkPlanted() {
    set +e
    checkerReport=$("$SWIMFOAM_PYTHON" "$1" "$2")
    local status=$?
    set -e
    echo "$checkerReport"
    [ $status -eq 1 ] || fail "the checker accepted the planted problems (status $status)"
}

# expectReported LINE: the checker's last report holds LINE
expectReported() {
    grep -qF -- "$1" <<< "$checkerReport" || fail "the checker missed: $1"
}

# checkFixedAndRepository CHECKER TREE MESSAGE: the checker accepts the
# planted tree once fixed, and the repository itself (its tracked files);
# MESSAGE says what a problem in the repository is
checkFixedAndRepository() {
    "$SWIMFOAM_PYTHON" "$1" "$2" || fail "the checker rejects the fixed tree"
    pass "the fixed tree passes"
    cd "$SWIM_TOP"
    git rev-parse --is-inside-work-tree > /dev/null 2>&1 \
        || fail "$SWIM_TOP is not a git checkout: the check needs its tracked files"
    "$SWIMFOAM_PYTHON" "$1" "$SWIM_TOP" || fail "$3 (listed above)"
}
