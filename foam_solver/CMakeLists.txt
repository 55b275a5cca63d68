# foam_solver/: OpenFOAM v1912 viscosity models. Optional: the rest of wetgran builds without OpenFOAM.
# WETGRAN_OPENFOAM=AUTO builds it where scripts/setup.sh --openfoam has installed OpenFOAM and its headers,
# ON stops with the reason where either is missing, OFF skips it.
#
# Debian's openfoam/libopenfoam ship the libraries (in /usr/lib) but no headers; the headers are the
# lnInclude folders of the source package's src/ tree, made by scripts/setup-openfoam.sh in a cache
# outside the repository (WETGRAN_OPENFOAM_HEADERS, the OpenFOAM folder of that cache).

set(WETGRAN_FOAM_FOUND FALSE PARENT_SCOPE)
if(WETGRAN_OPENFOAM STREQUAL "OFF")
  message(STATUS "foam_solver: skipped (WETGRAN_OPENFOAM=OFF)")
  return()
endif()

if(DEFINED ENV{WETGRAN_OPENFOAM_CACHE})
  set(_foam_default_headers "$ENV{WETGRAN_OPENFOAM_CACHE}/OpenFOAM")
else()
  set(_foam_default_headers "/var/cache/wetgran/openfoam-1912/OpenFOAM")
endif()
set(WETGRAN_OPENFOAM_HEADERS "${_foam_default_headers}" CACHE PATH
    "OpenFOAM v1912 source tree with lnInclude folders (made by scripts/setup-openfoam.sh)")

# The library folders foam_solver/ compiles against, as wmake's Make/options would list them.
set(_foam_src "${WETGRAN_OPENFOAM_HEADERS}/src")
set(WETGRAN_FOAM_INCLUDE_DIRS
    "${_foam_src}/OpenFOAM/lnInclude"
    "${_foam_src}/OSspecific/POSIX/lnInclude"
    "${_foam_src}/finiteVolume/lnInclude"
    "${_foam_src}/meshTools/lnInclude"
    "${_foam_src}/transportModels/incompressible/lnInclude")

set(_foam_problems "")
foreach(_hdr OpenFOAM/lnInclude/IOdictionary.H finiteVolume/lnInclude/fvCFD.H
             transportModels/incompressible/lnInclude/viscosityModel.H)
  if(NOT EXISTS "${_foam_src}/${_hdr}")
    list(APPEND _foam_problems "header ${_foam_src}/${_hdr} not found (run scripts/setup-openfoam.sh, or set WETGRAN_OPENFOAM_HEADERS)")
  endif()
endforeach()

# Debian puts the libraries straight into /usr/lib (libPstream.so there is the MPI one the solvers
# use; executables such as the tests must link it).
set(WETGRAN_FOAM_LIBRARIES "")
foreach(_lib OpenFOAM Pstream finiteVolume meshTools incompressibleTransportModels)
  find_library(WETGRAN_FOAM_LIB_${_lib} NAMES ${_lib}
               PATHS /usr/lib /usr/lib/openfoam /usr/lib/x86_64-linux-gnu
               NO_DEFAULT_PATH)
  if(WETGRAN_FOAM_LIB_${_lib})
    list(APPEND WETGRAN_FOAM_LIBRARIES "${WETGRAN_FOAM_LIB_${_lib}}")
  else()
    list(APPEND _foam_problems "library lib${_lib}.so not found in /usr/lib (apt-get install libopenfoam, or run scripts/setup-openfoam.sh)")
  endif()
endforeach()
find_program(WETGRAN_FOAM_BLOCKMESH blockMesh)
find_program(WETGRAN_FOAM_SIMPLEFOAM simpleFoam)
if(NOT WETGRAN_FOAM_BLOCKMESH OR NOT WETGRAN_FOAM_SIMPLEFOAM)
  list(APPEND _foam_problems "OpenFOAM tools blockMesh/simpleFoam not on PATH (apt-get install openfoam)")
endif()

if(_foam_problems)
  list(JOIN _foam_problems "\n  " _foam_why)
  if(WETGRAN_OPENFOAM STREQUAL "ON")
    message(FATAL_ERROR "foam_solver: WETGRAN_OPENFOAM=ON but OpenFOAM v1912 is not usable:\n  ${_foam_why}")
  endif()
  message(STATUS "foam_solver: skipped, OpenFOAM v1912 not found (WETGRAN_OPENFOAM=AUTO):\n  ${_foam_why}")
  return()
endif()

# What OpenFOAM's wmake rules (linux64Gcc, WM_DP, WM_LABEL_SIZE=32, Opt) define; the Debian libraries
# are built so. NoRepository: templates are instantiated from the .C files the headers include.
set(WETGRAN_FOAM_DEFINITIONS OPENFOAM=1912 WM_DP WM_LABEL_SIZE=32 NoRepository)
set(WETGRAN_FOAM_OPTIONS -m64 -pthread -ftemplate-depth-100 -Wno-unused-parameter
    -Wno-old-style-cast -Wno-deprecated-copy -Wno-class-memaccess -Wno-attributes)

# One interface target the library and its tests link to.
add_library(wetgranFoam INTERFACE)
target_include_directories(wetgranFoam SYSTEM INTERFACE ${WETGRAN_FOAM_INCLUDE_DIRS})
target_compile_definitions(wetgranFoam INTERFACE ${WETGRAN_FOAM_DEFINITIONS})
target_compile_options(wetgranFoam INTERFACE ${WETGRAN_FOAM_OPTIONS})
target_link_libraries(wetgranFoam INTERFACE ${WETGRAN_FOAM_LIBRARIES} dl m)

add_library(wetgranViscosityModels SHARED
    viscosityModels/granularRegularisation/granularRegularisation.C
    viscosityModels/granularViscosityModel/granularViscosityModel.C
    viscosityModels/muI/muI.C
    viscosityModels/granularPowerLaw/granularPowerLaw.C
    viscosityModels/granularTable/granularTable.C)
target_include_directories(wetgranViscosityModels PUBLIC
    viscosityModels/granularRegularisation viscosityModels/granularViscosityModel
    viscosityModels/muI
    viscosityModels/granularPowerLaw viscosityModels/granularTable)
target_link_libraries(wetgranViscosityModels PUBLIC wetgranFoam)
# OpenFOAM's headers are C++11/14 code; GoogleTest needs C++14, so the OpenFOAM side uses 14.
set_target_properties(wetgranViscosityModels PROPERTIES
    CXX_STANDARD 14
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# The boundary conditions of the core-box case (screened vents), a library of their own so that a
# case with OpenFOAM's own viscosity models loads no viscosity model of ours.
add_library(wetgranBoundaryConditions SHARED
    boundaryConditions/screenedVent/screenedVentFvPatchScalarField.C)
target_include_directories(wetgranBoundaryConditions PUBLIC boundaryConditions/screenedVent)
target_link_libraries(wetgranBoundaryConditions PUBLIC wetgranFoam)
set_target_properties(wetgranBoundaryConditions PROPERTIES
    CXX_STANDARD 14
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

set(WETGRAN_FOAM_FOUND TRUE PARENT_SCOPE)
set(WETGRAN_FOAM_LIBDIR "${CMAKE_BINARY_DIR}/lib" PARENT_SCOPE)
message(STATUS "foam_solver: building libwetgranViscosityModels.so against ${WETGRAN_OPENFOAM_HEADERS}")
