# Tests of the rheology module: see tests/CMakeLists.txt for wetgran_add_test().
# All fast (the whole suite runs in seconds): synthetic data with known answers.
wetgran_add_test(test_rheology
  SOURCES
    test_frictionLaw.cpp
    test_muOfI.cpp
    test_powerLaw.cpp
    test_piecewisePowerLaw.cpp
    test_muTable.cpp
    test_rheometerCsv.cpp
    test_cellTable.cpp
    test_writers.cpp
    test_flowRules.cpp
    test_muIBond.cpp
    test_carryRule.cpp
    test_calibration.cpp
  LIBS wetgran_rheology)

# The command end to end (needs the wetgran-fit executable).
wetgran_add_test(test_wetgran_fit
  SOURCES test_wetgranFit.cpp test_fitRefusals.cpp test_bandRefusal.cpp test_scaleCommands.cpp test_calibrateCommand.cpp
  LIBS wetgran_rheology)
target_compile_definitions(test_wetgran_fit PRIVATE WETGRAN_FIT_EXE="$<TARGET_FILE:wetgran-fit>")
add_dependencies(test_wetgran_fit wetgran-fit)
