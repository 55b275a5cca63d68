# dem/io: HDF5 snapshots and checkpoints, atomic writes, VTK particle series.
target_sources(wetgran_dem PRIVATE
  atomicWrite.cpp
  hdf5File.cpp
  snapshotFile.cpp)
