# Benchmarks: each prints its own figures (docs/performance.md). Not a ctest test:
# timings belong here, never in the unit tests.
add_library(wetgran_bench STATIC
  benchReport.cpp
  liggghtsData.cpp
  liggghtsRunner.cpp
  machine.cpp
  peerBenchmark.cpp
  peerInput.cpp
  peerSlab.cpp
  presetBenchmark.cpp
  projection.cpp
  slabSettle.cpp)
target_link_libraries(wetgran_bench PUBLIC wetgran_dem wetgran_dem_app wetgran_coarse_graining)
# The instruction set the benchmark reports is the one its own translation units were
# compiled for; the global compile options (CMakeLists.txt, WETGRAN_NATIVE_BUILD) give
# the library the same. The force kernel reports its own run-time choice.

add_executable(wetgran-bench wetgranBench.cpp)
target_link_libraries(wetgran-bench PRIVATE wetgran_bench CLI11::CLI11)
target_compile_definitions(wetgran-bench PRIVATE
  WETGRAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WETGRAN_BINARY_DIR="${CMAKE_BINARY_DIR}")

# The OpenFOAM viscosity models, where foam_solver/ is built (WETGRAN_OPENFOAM).
if(WETGRAN_FOAM_FOUND)
  add_subdirectory(foam)
endif()
