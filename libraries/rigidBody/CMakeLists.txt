swim_add_library(swimRigidBody)
target_link_libraries(swimRigidBody PUBLIC swimCore)
swim_use_foam(swimRigidBody finiteVolume meshTools functionObjects/forces:forces
    sixDoFRigidBodyMotion)
