# rheology/: the fitting layer (flow rules from DEM fields or rheometer data).
# One library, wetgran_rheology (readers, fits, writers), and the wetgran-fit command.
find_package(nlohmann_json 3.10 REQUIRED)

add_library(wetgran_rheology STATIC
  csvText.cpp
  cellTable.cpp
  cellTableHdf5.cpp
  cellTableCsv.cpp
  rheometerCsv.cpp
  pointSelection.cpp
  fitResult.cpp
  linearLeastSquares.cpp
  nonlinearLeastSquares.cpp
  frictionLaw.cpp
  muOfI.cpp
  powerLaw.cpp
  piecewisePowerLaw.cpp
  muTable.cpp
  syntheticFlowCurve.cpp
  openFoamDictionary.cpp
  flowRuleJson.cpp
  svgPlot.cpp
  report.cpp)
target_include_directories(wetgran_rheology PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wetgran_rheology
  PUBLIC wetgran_common Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::GSL)

add_executable(wetgran-fit app/wetgranFit.cpp app/fitCommands.cpp)
target_link_libraries(wetgran-fit PRIVATE wetgran_rheology CLI11::CLI11)
