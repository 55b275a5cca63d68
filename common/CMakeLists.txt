# common/: the pieces every stage shares, and nothing else: the HDF5 reader/writer, the
# atomic write (fsync, no visible temporary left behind), the version string, and the
# layout of the fields file (the contract between dem/coarse_graining, which writes it,
# and rheology/, which reads it; docs/file-formats.md). dem/ and rheology/ both link
# it; they still meet only through files, never through each other's code.
add_library(wetgran_common STATIC
  atomicWrite.cpp
  hdf5File.cpp
  version.cpp)
target_include_directories(wetgran_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wetgran_common PUBLIC Eigen3::Eigen PRIVATE hdf5::hdf5 ZLIB::ZLIB)
target_compile_definitions(wetgran_common PRIVATE WETGRAN_VERSION_STRING="${WETGRAN_VERSION_STRING}")
