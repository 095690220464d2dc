#!/usr/bin/env bash
# -refine R of the tutorials meshed by blockMesh (swimRunFunctions'
# refineBlockCounts, the C-grid by swimFoilCGrid --refine): at -refine 1.414
# each background cell count of system/blockMeshDict (three blocks along x,
# three across) times 1.414, rounded, plus the C-grid swimFoilCGrid reports,
# or, for oscillatingCylinder, plus the O-grid's 4 x nTheta x nR of
# system/cylinder/blockMeshDict, each times 1.414; at -refine 2 the cells
# refineMesh made when it split every cell of the default in two in x and y.
. "$(dirname "$0")/lib/common.sh"
start=$SECONDS

scaled() { awk -v n="$1" -v r="$2" 'BEGIN { printf "%d", int(n*r + 0.5) }'; }

# count DICT ENTRY R: the entry of the tutorial's dictionary times R, rounded
count() {
    local n
    n=$(foamDictionary -entry "$2" -value "$1") || fail "no $2 in $PWD/$1"
    scaled "$n" "$3"
}

# background R XA XS XB YSIDE YSTRIP: cells of the 3 x 3 blocks at R
background() {
    local r=$1 d=system/blockMeshDict
    echo $(( ($(count $d "$2" "$r") + $(count $d "$3" "$r") + $(count $d "$4" "$r")) \
        * (2*$(count $d "$5" "$r") + $(count $d "$6" "$r")) ))
}

# overset R: the cells of the moving grid at R (after ./Allrun -meshOnly)
overset() {
    if [ -f system/cylinder/blockMeshDict ]; then
        local d=system/cylinder/blockMeshDict
        echo $(( 4*$(count $d nTheta "$1")*$(count $d nR "$1") ))
    else
        local ni nj
        read -r ni nj < <(sed -n 's/.*C-grid \([0-9]*\) x \([0-9]*\) = .*/\1 \2/p' log.swimFoilCGrid)
        [ -n "${ni:-}" ] || fail "no C-grid size in $PWD/log.swimFoilCGrid"
        echo $((ni*nj))
    fi
}

# check TUTORIAL REFINEMESHCELLS XA XS XB YSIDE YSTRIP
check() {
    local tutorial=$1 refineMeshCells=$2 name=${1##*/} cells expected
    shift 2
    freshCase "$SWIM_TOP/tutorials/$tutorial" "blockRefinement_$name"
    ./Allclean > /dev/null 2>&1
    ./Allrun -meshOnly -refine 1.414 > log.Allrun 2>&1 \
        || { tail log.Allrun; fail "$name: mesh generation at -refine 1.414"; }
    # the counts of blockMeshDict itself: move the refinement aside
    mv system/blockMeshRefinement refinement.1.414
    [ ! -f system/cylinder/blockMeshRefinement ] \
        || mv system/cylinder/blockMeshRefinement cylinderRefinement.1.414
    expected=$(( $(background 1.414 "$@") + $(overset 1.414) ))
    cells=$(meshCells)
    [ "$cells" -eq "$expected" ] \
        || fail "$name -refine 1.414: $cells cells, $expected expected"

    ./Allclean > /dev/null 2>&1
    [ ! -e system/blockMeshRefinement ] || fail "$name: Allclean left system/blockMeshRefinement"
    ./Allrun -meshOnly -refine 2 > log.Allrun 2>&1 \
        || { tail log.Allrun; fail "$name: mesh generation at -refine 2"; }
    cells=$(meshCells)
    [ "$cells" -eq "$refineMeshCells" ] \
        || fail "$name -refine 2: $cells cells, refineMesh's $refineMeshCells expected"
    pass "$name: -refine 1.414 $expected cells, -refine 2 $cells as refineMesh"
}

check control/carangiformSpeed 32816 nxAhead nxStrip nxBehind nySide nyStrip
check validation/heavePitchFoil 66796 nxUpstream nxBox nxWake nySide nyBox
check tethered/mackerelStrouhalSweep 26272 nxUpstream nxBox nxWake nySide nyBox
check selfPropelled/robotFishCounterflow 16540 nxAhead nxStrip nxBehind nySide nyStrip
check tethered/undulatingFoil2D 51932 nxUpstream nxBox nxWake nySide nyBox
check validation/oscillatingCylinder 71232 nxUpstream nxBox nxWake nySide nyBox

# a bad factor stops with a message naming it
cd "$WORK/blockRefinement_oscillatingCylinder"
./Allclean > /dev/null 2>&1
if ./Allrun -meshOnly -refine two > log.Allrun 2>&1; then
    fail "-refine two accepted"
fi
grep -q "refinement must be a positive number, not 'two'" log.Allrun \
    || { cat log.Allrun >&2; fail "no message naming the refinement"; }
pass "-refine two refused ($((SECONDS - start)) s)"
