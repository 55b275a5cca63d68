# Contracts between the stages of the chain (docs/architecture.md): the stages share
# no code, only files, so these suites link both sides of a file and check that what
# one writes the other reads unchanged. See tests/CMakeLists.txt for wetgran_add_test().
wetgran_add_test(test_stage_contracts
  SOURCES
    test_fieldsToRheology.cpp
  LIBS wetgran_coarse_graining wetgran_rheology)
