# Contracts between the stages of the chain (docs/architecture.md): the stages share
# no code, only files, so these suites link both sides of a file and check that what
# one writes the other reads unchanged. See tests/CMakeLists.txt for wetgran_add_test().
wetgran_add_test(test_stage_contracts
  SOURCES
    test_fieldsToRheology.cpp
  LIBS wetgran_coarse_graining wetgran_rheology)

# The chain as one Snakemake workflow on the tiny preset (workflow/chain.smk,
# cases/chain/tiny.yaml; docs/chain.md): every stage, the report, and the report's
# numbers against the stage files. Registered always; skips (77) where snakemake,
# OpenFOAM or the wetgran OpenFOAM library are missing. It uses both cores: RUN_SERIAL.
if(TARGET wetgranViscosityModels)
  set(_chain_lib $<TARGET_FILE_DIR:wetgranViscosityModels>)
else()
  set(_chain_lib ${CMAKE_BINARY_DIR}/lib)
endif()
add_test(NAME chain.tiny
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chainTiny.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE_DIR:wetgran-dem> ${_chain_lib} ${CMAKE_CURRENT_BINARY_DIR}/chainTiny)
set_tests_properties(chain.tiny PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "chain;foam;case" RUN_SERIAL TRUE)
add_test(NAME chain.slurmDryRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chainSlurmDryRun.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/chainSlurmDryRun)
set_tests_properties(chain.slurmDryRun PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS "chain")
# The sweep campaign over V_b, theta and mu_C (workflow/sweep.smk): its DAG and the
# configurations it writes; no DEM run.
add_test(NAME workflow.sweepDryRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweepDryRun.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE_DIR:wetgran-dem> ${CMAKE_CURRENT_BINARY_DIR}/sweepDryRun)
set_tests_properties(workflow.sweepDryRun PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS "chain")
# The calibration campaign (workflow/calibration.smk, cases/calibration/tiny.yaml; issue
# 16): known parameters recovered from a flow curve the chain made with them, within the
# uncertainty the campaign reports. Two cores: RUN_SERIAL.
add_test(NAME calibration.recoversKnownParameters
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/calibrationTiny.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE_DIR:wetgran-dem> ${_chain_lib} ${CMAKE_CURRENT_BINARY_DIR}/calibrationTiny)
# About 4 min on 2 free cores (14 DEM runs of ~30 s, 14 viscometer sweeps); its numbers
# and why the ring is this size: docs/calibration.md, "The test".
set_tests_properties(calibration.recoversKnownParameters PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 1200 LABELS "chain;foam;calibration" RUN_SERIAL TRUE)
# Its F35 + sodium silicate preset: the DAG (14 DEM runs and what follows) and the
# configurations it writes; no DEM run.
add_test(NAME calibration.dryRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/calibrationDryRun.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE_DIR:wetgran-dem> ${_chain_lib} ${CMAKE_CURRENT_BINARY_DIR}/calibrationDryRun)
set_tests_properties(calibration.dryRun PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS "chain;calibration")
# The paper study (workflow/paperStudy.smk, docs/paper-study.md; issue 13): its figures and
# table rebuilt from the kept results, the table equal to the committed one, its DAG.
add_test(NAME paperStudy.figures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paperStudyFigures.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE_DIR:wetgran-fit> ${CMAKE_CURRENT_BINARY_DIR}/paperStudyFigures)
set_tests_properties(paperStudy.figures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "chain;paperStudy")
