# Tests of foam_solver/ (libwetgranViscosityModels.so) and cases/couetteViscometer,
# included from tests/foam_solver/CMakeLists.txt.
#
# Where OpenFOAM v1912 was not found (WETGRAN_FOAM_FOUND false) the tests are not
# built; one test, foam_solver.skipped, says so in ctest's output (SKIP_RETURN_CODE).

if(NOT WETGRAN_FOAM_FOUND)
  add_test(NAME foam_solver.skipped
           COMMAND sh -c "echo 'SKIPPED: OpenFOAM v1912 or its headers not found at configure time (WETGRAN_OPENFOAM=${WETGRAN_OPENFOAM}); scripts/setup.sh --openfoam installs them'; exit 77")
  set_tests_properties(foam_solver.skipped PROPERTIES SKIP_RETURN_CODE 77 LABELS foam)
  return()
endif()

# Model unit tests: GoogleTest linked with OpenFOAM, on a blockMesh box made by the test.
add_executable(test_foam_viscosityModels
    ${CMAKE_CURRENT_LIST_DIR}/test_viscosityModels.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_granularTable.cpp
    ${CMAKE_CURRENT_LIST_DIR}/foamTestMesh.cpp)
target_link_libraries(test_foam_viscosityModels PRIVATE wetgranViscosityModels GTest::gtest_main)
set_target_properties(test_foam_viscosityModels PROPERTIES CXX_STANDARD 14)
# Debian's libOpenFOAM reads etc/controlDict while it loads, before main(): running the
# binary needs WM_PROJECT_DIR, so the tests are found by scanning the sources
# (gtest_add_tests), not by running the binary at build time (gtest_discover_tests).
set(_foam_env "WM_PROJECT_DIR=/usr/share/openfoam" "FOAM_ETC=/usr/share/openfoam/etc")
gtest_add_tests(TARGET test_foam_viscosityModels
    TEST_PREFIX "foam_solver."
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    TEST_LIST _foam_unit_tests)
set_tests_properties(${_foam_unit_tests} PROPERTIES ENVIRONMENT "${_foam_env}" LABELS foam TIMEOUT 120)

# cases/couetteViscometer with power-law fluids against the analytic torque of
# annular Couette flow, and serial vs parallel torque (shell scripts, exit 77 = skipped).
set(_couette_case ${CMAKE_SOURCE_DIR}/cases/couetteViscometer)
# The scripts source cases/foamEnvironment.sh of this checkout (WETGRAN_SOURCE_DIR).
set(_couette_env ${_foam_env} "WETGRAN_LIBDIR=${WETGRAN_FOAM_LIBDIR}" "WETGRAN_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
add_test(NAME couetteViscometer.powerLawAnalytic
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/couettePowerLaw.sh ${_couette_case}
                 ${CMAKE_CURRENT_BINARY_DIR}/couette/powerLaw)
set_tests_properties(couetteViscometer.powerLawAnalytic PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "${_couette_env}" LABELS "foam;case")
add_test(NAME couetteViscometer.parallelTorque
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/couetteParallel.sh ${_couette_case}
                 ${CMAKE_CURRENT_BINARY_DIR}/couette/parallel)
set_tests_properties(couetteViscometer.parallelTorque PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 900 ENVIRONMENT "${_couette_env}" LABELS "foam;case" RUN_SERIAL TRUE)

# Allsweep + wetgran-fit end to end: a power-law fluid's flow curve fitted back.
if(TARGET wetgran-fit)
  set(_wetgran_fit $<TARGET_FILE:wetgran-fit>)
else()
  set(_wetgran_fit "")
endif()
add_test(NAME couetteViscometer.sweepFit
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/couetteSweepFit.sh ${_couette_case}
                 ${CMAKE_CURRENT_BINARY_DIR}/couette/sweepFit "${_wetgran_fit}")
set_tests_properties(couetteViscometer.sweepFit PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "${_couette_env}" LABELS "foam;case")

# The flow-rule safety checks in the case (seconds: 4 x 4 cells, 5 iterations): a DEM
# table's strainRateFactor is taken from the table, a conflicting one stops the run, and
# an ill-posed power law (alpha > 1) is warned about once in log.simpleFoam.
add_test(NAME couetteViscometer.flowRuleSafety
         COMMAND ${CMAKE_CURRENT_LIST_DIR}/couetteFlowRuleSafety.sh ${_couette_case}
                 ${CMAKE_CURRENT_BINARY_DIR}/couette/flowRuleSafety)
set_tests_properties(couetteViscometer.flowRuleSafety PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 120 ENVIRONMENT "${_couette_env}" LABELS "foam;case")
