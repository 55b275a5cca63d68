# dem/: the DEM rheometer. One library, wetgran_dem, assembled from one folder per
# concept (each folder's CMakeLists.txt adds its sources), plus the coarse-graining
# library and the wetgran-dem command.
add_library(wetgran_dem STATIC)
target_include_directories(wetgran_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wetgran_dem PUBLIC wetgran_common Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE tomlplusplus::tomlplusplus)

add_subdirectory(core)          # particles, snapshots, vectors
add_subdirectory(config)        # run parameters and their TOML reader
add_subdirectory(interaction)   # contact laws: normal, tangential, capillary, rolling
add_subdirectory(neighbour)     # linked cells, Verlet lists, contact history
add_subdirectory(geometry)      # periodic boundaries, planar walls, particle radii
add_subdirectory(integration)   # time integration of Eq. 4-5
add_subdirectory(engine)        # the DEM engine: particles, lists, forces, stepping
add_subdirectory(experiments)   # what drives it: the split-bottom rheometer, the bridge test
add_subdirectory(io)            # HDF5 checkpoints and snapshots, VTK particle files
add_subdirectory(coarse_graining)  # micro-macro transition (its own library)
add_subdirectory(app)           # the wetgran-dem command
