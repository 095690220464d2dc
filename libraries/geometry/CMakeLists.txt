# libswimGeometry (the target has another name: swimGeometry is the utility)
swim_add_library(swimGeometryLib)
set_target_properties(swimGeometryLib PROPERTIES OUTPUT_NAME swimGeometry)
# kinematicsInput: the bounded keyword reads
target_link_libraries(swimGeometryLib PUBLIC swimCore)
swim_use_foam(swimGeometryLib fileFormats surfMesh meshTools)
