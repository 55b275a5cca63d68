# wetgran: from a DEM rheometer to OpenFOAM flow rules for weakly wetted granular media.
# One build for the whole chain: dem/ -> rheology/ -> foam_solver/ (optional), tests/, bench/.
cmake_minimum_required(VERSION 3.18)
project(wetgran VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The default build runs on any x86-64 machine; WETGRAN_NATIVE tunes for this CPU
# (AVX-512 where present). -fno-math-errno lets GCC vectorise sqrt in the force loop.
option(WETGRAN_NATIVE "Tune for the build machine's CPU (-march=native)" OFF)
# AVX-512F/AVX2/SSE2 variants of the pair kernel, picked at run time by the CPU (2x
# faster here than SSE2 alone). They round alike (the kernel is built without FMA,
# dem/interaction/CMakeLists.txt); OFF builds the SSE2 variant only.
option(WETGRAN_KERNEL_VARIANTS "Compile the pair kernel for several instruction sets" ON)
option(WETGRAN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(WETGRAN_BUILD_BENCH "Build the benchmarks in bench/" ON)
set(WETGRAN_OPENFOAM "AUTO" CACHE STRING "Build foam_solver/ against OpenFOAM v1912: AUTO, ON or OFF")
set_property(CACHE WETGRAN_OPENFOAM PROPERTY STRINGS AUTO ON OFF)

add_compile_options(-Wall -Wextra -fno-math-errno)

# Reliability builds (docs/testing.md, scripts/sanitizers.sh), each in its own folder.
# WETGRAN_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on all our code; any
# finding aborts the test. WETGRAN_FUZZ (clang only): libFuzzer targets of the readers
# in tests/fuzz/ (ctest label `fuzz`); the libraries get coverage instrumentation.
option(WETGRAN_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(WETGRAN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(WETGRAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(WETGRAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WETGRAN_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(WETGRAN_NATIVE)
  add_compile_options(-march=native)
  add_compile_definitions(WETGRAN_NATIVE_BUILD)
endif()
if(WETGRAN_KERNEL_VARIANTS)
  add_compile_definitions(WETGRAN_KERNEL_VARIANTS)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)  # crc32 of the checkpoint and snapshot datasets (common/hdf5File)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

# The version string written into every output file's metadata is made at build time
# (common/CMakeLists.txt, cmake/writeVersion.cmake).

add_subdirectory(common)   # shared by dem/ and rheology/: HDF5, atomic write, version, fields layout
add_subdirectory(dem)
add_subdirectory(rheology)
add_subdirectory(foam_solver)

if(WETGRAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  if(WETGRAN_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()

if(WETGRAN_BUILD_BENCH)
  add_subdirectory(bench)
  if(WETGRAN_BUILD_TESTS)
    add_subdirectory(tests/bench)  # after bench/: it tests wetgran_bench
  endif()
endif()
