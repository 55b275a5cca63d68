# dem/io: HDF5 snapshots and checkpoints, VTK particle series (the HDF5 layer and the
# atomic write are common/'s).
target_sources(wetgran_dem PRIVATE
  bridgeEventColumns.cpp
  checkpointFile.cpp
  runId.cpp
  particleColumns.cpp
  particleSeries.cpp
  snapshotFile.cpp
  stateChecks.cpp)
