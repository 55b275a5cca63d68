# rheology/: the fitting layer (flow rules from DEM fields or rheometer data), one
# folder per role: readers/ (rheometer CSV, cell tables from fields.h5 or cells.csv),
# fits/ (the laws, their least squares, and the flow-rule table that names them),
# calibration/ (DEM parameters from a rheometer's curves: design table, response surface),
# writers/ (OpenFOAM dictionaries, JSON, the report), plots/ (SVG), app/ (wetgran-fit).
# One library, wetgran_rheology, and the wetgran-fit command. It links common/ (HDF5,
# atomic write, version, the fields-file layout), never dem/.
find_package(nlohmann_json 3.10 REQUIRED)

add_library(wetgran_rheology STATIC
  readers/csvText.cpp
  readers/cellTable.cpp
  readers/cellTableHdf5.cpp
  readers/cellTableCsv.cpp
  readers/runMaterial.cpp
  readers/targetMaterial.cpp
  readers/rheometerCsv.cpp
  readers/syntheticFlowCurve.cpp
  fits/pointSelection.cpp
  fits/fitResult.cpp
  fits/linearLeastSquares.cpp
  fits/nonlinearLeastSquares.cpp
  fits/frictionLaw.cpp
  fits/muOfI.cpp
  fits/powerLaw.cpp
  fits/piecewisePowerLaw.cpp
  fits/muTable.cpp
  fits/muIBond.cpp
  fits/carryRule.cpp
  fits/flowRules.cpp
  calibration/designTable.cpp
  calibration/responseSurface.cpp
  calibration/calibration.cpp
  writers/openFoamDictionary.cpp
  writers/flowRuleJson.cpp
  writers/report.cpp
  writers/dimensionlessRuleJson.cpp
  writers/calibrationJson.cpp
  plots/svgPlot.cpp
  plots/fitPlots.cpp)
target_include_directories(wetgran_rheology PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wetgran_rheology
  PUBLIC wetgran_common Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::GSL tomlplusplus::tomlplusplus)

add_executable(wetgran-fit app/wetgranFit.cpp app/fitInputs.cpp app/fitCommands.cpp app/scaleCommands.cpp app/calibrateCommand.cpp)
target_link_libraries(wetgran-fit PRIVATE wetgran_rheology CLI11::CLI11)
