swim_add_application(overSwimFoam)
# swimMotionSolvers (and with it swimRigidBody, swimKinematics, swimCore) is linked so
# that cases need no libs/motionSolverLibs entries
target_link_libraries(overSwimFoam PRIVATE swimMotionSolvers)
swim_use_foam(overSwimFoam
    finiteVolume
    fvOptions
    meshTools
    sampling
    TurbulenceModels/turbulenceModels:turbulenceModels
    TurbulenceModels/incompressible:incompressibleTurbulenceModels
    transportModels/incompressible:incompressibleTransportModels
    dynamicMesh
    dynamicFvMesh
    topoChangerFvMesh
    overset)
# Headers outside lnInclude, as OpenFOAM's incompressible solvers use them
target_include_directories(overSwimFoam SYSTEM PRIVATE
    ${FOAM_SRC}/transportModels
    ${FOAM_SRC}/transportModels/incompressible/singlePhaseTransportModel)
