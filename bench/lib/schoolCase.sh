# swimFoam benchmarks and case tests: the one-swimmer reference of the
# school tutorials (schools/carangiformPair2D, schools/diamond2D), sourced
# by bench/schoolPair, studies/schoolPair2D/sweep and
# tests/cases/test_schoolFarSwimmer.sh.
#
#   leaderAloneCase LAYOUT   in the current directory, a copy of a school
#                            tutorial: the mesh of system/layout.LAYOUT's
#                            background with the leader's C-grid only (the
#                            commands of the tutorial's Allrun for one
#                            swimmer), the other swimmers' entries (their
#                            swimmerMotion entries and swimPerf<Swimmer>
#                            function objects) removed from the
#                            dictionaries
#
# Needs swimFoam's environment (etc/bashrc).

leaderAloneCase() {
    local layout=$1
    _schoolRun() { "$@" > "log.${1##*/}" 2>&1 || { tail "log.${1##*/}" >&2; return 1; }; }
    cp "system/layout.$layout" system/layout || return 1
    echo "followerPhaseLag 0;" >> system/layout
    _schoolRun blockMesh || return 1
    _schoolRun swimFoilCGrid --spacing-le 0.006 --spacing-te 0.02 --spacing-max 0.03 \
        --spacing-wall 0.003 --spacing-wall-te 0.006 --growth-normal 1.15 \
        --wall-name leader --cell-zone leaderBlock --output constant/leader/polyMesh \
        || return 1
    _schoolRun mergeMeshes . . -addRegion leader -overwrite || return 1
    rm -rf constant/leader 0 && cp -r 0.orig 0
    foamDictionary system/setFieldsDict -entry regions -set \
        "( zoneToCell { zone leaderBlock; fieldValues ( volScalarFieldValue zoneID 1 ); } )" \
        > /dev/null || return 1
    _schoolRun setFields || return 1
    local other
    for other in $(foamDictionary constant/dynamicMeshDict \
                       -entry swimmerMotionCoeffs/swimmers -keywords); do
        [ "$other" = leader ] && continue
        foamDictionary constant/dynamicMeshDict \
            -entry "swimmerMotionCoeffs/swimmers/$other" -remove > /dev/null || return 1
        foamDictionary system/controlDict -entry "functions/swimPerf${other^}" -remove \
            > /dev/null || return 1
    done
}
