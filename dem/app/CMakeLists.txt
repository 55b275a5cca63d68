# dem/app: the wetgran-dem command. The run loop and the subcommands live in a small
# library (wetgran_dem_app) so that tests drive exactly what the command runs.
add_library(wetgran_dem_app STATIC
  capillaryValidationCommand.cpp
  coarseGrainCommand.cpp
  outputSchedule.cpp
  memoryEstimate.cpp
  progressMeter.cpp
  runDriver.cpp
  runLoop.cpp
  snapshotList.cpp
  stopSignal.cpp
  structureCommand.cpp)
target_include_directories(wetgran_dem_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wetgran_dem_app PUBLIC wetgran_dem wetgran_coarse_graining OpenMP::OpenMP_CXX)

add_executable(wetgran-dem main.cpp)
target_link_libraries(wetgran-dem PRIVATE wetgran_dem_app CLI11::CLI11)
