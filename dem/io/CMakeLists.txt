# dem/io: HDF5 snapshots and checkpoints, atomic writes, VTK particle series.
target_sources(wetgran_dem PRIVATE
  atomicWrite.cpp
  checkpointFile.cpp
  hdf5File.cpp
  particleSeries.cpp
  snapshotFile.cpp)
