# Locate OpenFOAM v1912 headers and libraries and define helpers that build
# swimFoam's libraries and applications with OpenFOAM's ABI-relevant flags.
#
#   FOAM_SRC     OpenFOAM's src/ with lnInclude directories (from the environment
#                of a sourced OpenFOAM, or SWIMFOAM_FOAM_SRC set by etc/bashrc)
#   FOAM_LIBBIN  directory holding libOpenFOAM.so (default /usr/lib, Debian)
#   FOAM_APP     OpenFOAM's applications/ sources, whose stock solver files a
#                derived solver includes (from the environment: a sourced
#                OpenFOAM, or etc/bashrc once etc/install-dependencies has
#                unpacked the tree; else beside FOAM_SRC)

if(DEFINED ENV{FOAM_SRC})
    set(FOAM_SRC $ENV{FOAM_SRC} CACHE PATH "OpenFOAM src directory")
elseif(DEFINED ENV{SWIMFOAM_FOAM_SRC})
    set(FOAM_SRC $ENV{SWIMFOAM_FOAM_SRC} CACHE PATH "OpenFOAM src directory")
endif()
if(NOT FOAM_SRC OR NOT EXISTS ${FOAM_SRC}/OpenFOAM/lnInclude/fvCFD.H AND NOT EXISTS ${FOAM_SRC}/finiteVolume/lnInclude/fvCFD.H)
    message(FATAL_ERROR
        "OpenFOAM headers not found (FOAM_SRC='${FOAM_SRC}'). "
        "Run etc/install-dependencies and source etc/bashrc, or source an ESI OpenFOAM v1912.")
endif()

if(DEFINED ENV{FOAM_LIBBIN})
    set(FOAM_LIBBIN $ENV{FOAM_LIBBIN} CACHE PATH "OpenFOAM library directory")
else()
    set(FOAM_LIBBIN /usr/lib CACHE PATH "OpenFOAM library directory")
endif()
if(DEFINED ENV{FOAM_APP})
    set(FOAM_APP $ENV{FOAM_APP} CACHE PATH "OpenFOAM applications directory")
else()
    get_filename_component(_foamApp ${FOAM_SRC}/../applications ABSOLUTE)
    set(FOAM_APP ${_foamApp} CACHE PATH "OpenFOAM applications directory")
endif()
message(STATUS "OpenFOAM headers: ${FOAM_SRC}; libraries: ${FOAM_LIBBIN}; applications: ${FOAM_APP}")

add_library(OpenFOAMFlags INTERFACE)
target_compile_definitions(OpenFOAMFlags INTERFACE
    OPENFOAM=1912 WM_DP WM_LABEL_SIZE=32 NoRepository linux64)
target_compile_options(OpenFOAMFlags INTERFACE
    -m64 -pthread -ftemplate-depth-100
    -Wall -Wextra -Wno-unused-parameter -Wno-deprecated-declarations)
target_link_options(OpenFOAMFlags INTERFACE -pthread -Wl,--no-as-needed)
target_include_directories(OpenFOAMFlags SYSTEM INTERFACE
    ${FOAM_SRC}/OpenFOAM/lnInclude
    ${FOAM_SRC}/OSspecific/POSIX/lnInclude)
target_link_directories(OpenFOAMFlags INTERFACE ${FOAM_LIBBIN})
target_link_libraries(OpenFOAMFlags INTERFACE OpenFOAM dl m)

# Include the lnInclude directories of the named OpenFOAM libraries and
# link them:  swim_use_foam(target  finiteVolume meshTools ...)
# (a name "dir:lib" uses src/dir for headers and libLib for linking)
function(swim_use_foam target)
    foreach(entry ${ARGN})
        string(REPLACE ":" ";" parts ${entry})
        list(GET parts 0 dir)
        list(LENGTH parts n)
        if(n GREATER 1)
            list(GET parts 1 lib)
        else()
            get_filename_component(lib ${dir} NAME)
        endif()
        if(NOT EXISTS ${FOAM_SRC}/${dir}/lnInclude)
            message(FATAL_ERROR "missing ${FOAM_SRC}/${dir}/lnInclude")
        endif()
        target_include_directories(${target} SYSTEM PUBLIC ${FOAM_SRC}/${dir}/lnInclude)
        if(NOT lib STREQUAL "-")
            target_link_libraries(${target} PUBLIC ${lib})
        endif()
    endforeach()
endfunction()

# A swimFoam shared library from every .C below its directory
function(swim_add_library name)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
    add_library(${name} SHARED ${sources})
    target_link_libraries(${name} PUBLIC OpenFOAMFlags)
    # every class folder is an include directory, as lnInclude would be
    file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.H)
    set(dirs "")
    foreach(h ${headers})
        get_filename_component(d ${h} DIRECTORY)
        list(APPEND dirs ${d})
    endforeach()
    list(REMOVE_DUPLICATES dirs)
    target_include_directories(${name} PUBLIC ${dirs})
endfunction()

# A swimFoam application (solver or utility) from the .C files of the calling
# directory (not its subdirectories), built with OpenFOAM's flags and written
# to SWIM_APPBIN; the directory is an include directory for its local .H files.
# Applications also link Pstream: inline parallel queries (Pstream::parRun())
# reference its data directly, which a shared library may leave unresolved.
# Link the swimFoam and OpenFOAM libraries it needs afterwards:
#   swim_add_application(swimKinematicsPreview)
#   target_link_libraries(swimKinematicsPreview PRIVATE swimKinematics)
#   swim_use_foam(swimKinematicsPreview fileFormats surfMesh)
function(swim_add_application name)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE OpenFOAMFlags Pstream)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${SWIM_APPBIN})
endfunction()
