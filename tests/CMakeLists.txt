# GoogleTest suites, one folder per library; run with ctest (README.md).
# wetgran_add_test(NAME SOURCES... LIBS ...) builds one suite and registers its cases.
function(wetgran_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "WETGRAN_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(common)
add_subdirectory(dem)
add_subdirectory(coarse_graining)
add_subdirectory(rheology)
add_subdirectory(chain)
add_subdirectory(foam_solver)

# The folders are the layers (docs/architecture.md): no include reaches up.
add_test(NAME Layers.NoIncludeReachesUp
         COMMAND ${CMAKE_SOURCE_DIR}/tests/layering/checkLayers.sh ${CMAKE_SOURCE_DIR})
