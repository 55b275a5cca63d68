# libFuzzer targets of the readers (WETGRAN_FUZZ=ON with clang; docs/testing.md): one
# per file a user hands in — rheometer CSV, run configuration TOML, fields.h5,
# checkpoint. Each runs as a ctest test for WETGRAN_FUZZ_SECONDS (label `fuzz`),
# seeded from the shipped files and, for the HDF5 readers, from tiny files that
# fuzz_make_seeds writes with the real writers (test fixture fuzz.seeds).
set(WETGRAN_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest")

function(wetgran_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE WETGRAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

wetgran_add_fuzz_target(fuzz_rheometer_csv SOURCES fuzz_rheometerCsv.cpp LIBS wetgran_rheology)
wetgran_add_fuzz_target(fuzz_config_toml SOURCES fuzz_configToml.cpp LIBS wetgran_dem)
wetgran_add_fuzz_target(fuzz_fields_h5 SOURCES fuzz_fieldsHdf5.cpp LIBS wetgran_rheology)
wetgran_add_fuzz_target(fuzz_checkpoint SOURCES fuzz_checkpoint.cpp LIBS wetgran_dem)

add_executable(fuzz_make_seeds makeSeeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE wetgran_dem wetgran_rheology)
target_compile_definitions(fuzz_make_seeds PRIVATE WETGRAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set(run ${CMAKE_CURRENT_SOURCE_DIR}/runFuzz.sh)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME fuzz.seeds COMMAND fuzz_make_seeds ${seeds})
set_tests_properties(fuzz.seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz.seeds)

file(GLOB csvSeeds ${PROJECT_SOURCE_DIR}/cases/rheometer/*.csv)
file(GLOB tomlSeeds ${PROJECT_SOURCE_DIR}/cases/dem/*.toml ${PROJECT_SOURCE_DIR}/cases/dem/validation/*.toml)
add_test(NAME fuzz.rheometerCsv
         COMMAND ${run} $<TARGET_FILE:fuzz_rheometer_csv> ${WETGRAN_FUZZ_SECONDS} ${work}/rheometerCsv ${csvSeeds})
add_test(NAME fuzz.configToml
         COMMAND ${run} $<TARGET_FILE:fuzz_config_toml> ${WETGRAN_FUZZ_SECONDS} ${work}/configToml ${tomlSeeds})
add_test(NAME fuzz.fieldsH5
         COMMAND ${run} $<TARGET_FILE:fuzz_fields_h5> ${WETGRAN_FUZZ_SECONDS} ${work}/fieldsH5 ${seeds}/fields)
add_test(NAME fuzz.checkpoint
         COMMAND ${run} $<TARGET_FILE:fuzz_checkpoint> ${WETGRAN_FUZZ_SECONDS} ${work}/checkpoint ${seeds}/checkpoint)
math(EXPR fuzzTimeout "${WETGRAN_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz.rheometerCsv fuzz.configToml fuzz.fieldsH5 fuzz.checkpoint
                     PROPERTIES LABELS fuzz TIMEOUT ${fuzzTimeout})
set_tests_properties(fuzz.fieldsH5 fuzz.checkpoint PROPERTIES FIXTURES_REQUIRED fuzz.seeds)
