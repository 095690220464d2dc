find_package(Eigen3 REQUIRED)
swim_add_library(swimRigidBody)
# interfaceQuasiNewton: Eigen's least squares
target_link_libraries(swimRigidBody PUBLIC swimCore Eigen3::Eigen)
swim_use_foam(swimRigidBody finiteVolume meshTools functionObjects/forces:forces
    sixDoFRigidBodyMotion)
# viscousStress: the turbulence and transport models' stress
swim_use_foam(swimRigidBody TurbulenceModels/turbulenceModels:turbulenceModels
    TurbulenceModels/incompressible:incompressibleTurbulenceModels
    transportModels/incompressible:incompressibleTransportModels)
target_include_directories(swimRigidBody SYSTEM PUBLIC ${FOAM_SRC}/transportModels)
