# wetgran-foam-bench: the OpenFOAM viscosity models' time per update on the core-box mesh
# (docs/performance.md, "OpenFOAM viscosity models"). Built only where foam_solver/ is
# (WETGRAN_FOAM_FOUND: OpenFOAM v1912's headers and libraries, foam_solver/CMakeLists.txt).
# C++17 like the rest of bench/: OpenFOAM v1912's headers compile as such; the models'
# library stays C++14.
add_executable(wetgran-foam-bench
    foamBench.cpp
    coreBoxMesh.cpp
    flowState.cpp
    viscosityTiming.cpp
    ${PROJECT_SOURCE_DIR}/bench/machine.cpp)
target_include_directories(wetgran-foam-bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(wetgran-foam-bench PRIVATE wetgranViscosityModels wetgran_common CLI11::CLI11)
target_compile_definitions(wetgran-foam-bench PRIVATE WETGRAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# That it runs, on a coarse core box (5 mm cells, a few updates: seconds). No timing is
# checked: timings belong in docs/performance.md, never in a test's verdict.
if(WETGRAN_BUILD_TESTS)
  add_test(NAME bench.foamViscosityRuns
           COMMAND wetgran-foam-bench --cell-size 5 --updates 3 --reps 2)
  set_tests_properties(bench.foamViscosityRuns PROPERTIES
      ENVIRONMENT "WM_PROJECT_DIR=/usr/share/openfoam;FOAM_ETC=/usr/share/openfoam/etc"
      PASS_REGULAR_EXPRESSION "time per viscosity update.*muI.*granularPowerLaw.*powerLaw"
      LABELS "foam;bench" TIMEOUT 120)
endif()
