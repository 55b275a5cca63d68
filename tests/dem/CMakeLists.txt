# Tests of the dem module: see tests/CMakeLists.txt for wetgran_add_test().

# dem/io and dem/config (owner: io helper)
wetgran_add_test(test_io_snapshot SOURCES test_io_snapshot.cpp LIBS wetgran_dem)
wetgran_add_test(test_config SOURCES test_config.cpp LIBS wetgran_dem)
wetgran_add_test(test_checkpoint SOURCES test_checkpoint.cpp LIBS wetgran_dem)
wetgran_add_test(test_checkpoint_integrity SOURCES test_checkpoint_integrity.cpp LIBS wetgran_dem)
wetgran_add_test(test_io_files SOURCES test_io_files.cpp LIBS wetgran_dem)
wetgran_add_test(test_config_presets SOURCES test_config_presets.cpp LIBS wetgran_dem)
wetgran_add_test(test_io_schedule SOURCES test_io_schedule.cpp LIBS wetgran_dem_app)
wetgran_add_test(test_io_coarse_grain SOURCES test_io_coarse_grain.cpp LIBS wetgran_dem_app)
wetgran_add_test(test_run_folder SOURCES test_run_folder.cpp LIBS wetgran_dem_app)
target_link_libraries(test_run_folder PRIVATE hdf5::hdf5)  # reads the ids with the C API
wetgran_add_test(test_checkpoint_resume SOURCES test_checkpoint_resume.cpp LIBS wetgran_dem_app)
wetgran_add_test(test_resume_seam SOURCES test_resume_seam.cpp LIBS wetgran_dem_app)
# The kill -9 test runs the real command in a child process.
add_dependencies(test_checkpoint_resume wetgran-dem)
target_compile_definitions(test_checkpoint_resume PRIVATE WETGRAN_DEM_EXE="$<TARGET_FILE:wetgran-dem>")

# physics of the engine (owner: engine helper)
wetgran_add_test(test_collision SOURCES test_collision.cpp LIBS wetgran_dem)
wetgran_add_test(test_capillary SOURCES test_capillary.cpp LIBS wetgran_dem)
wetgran_add_test(test_bridge_during_overlap SOURCES test_bridgeDuringOverlap.cpp LIBS wetgran_dem)
wetgran_add_test(test_tangential SOURCES test_tangential.cpp LIBS wetgran_dem)
wetgran_add_test(test_periodic SOURCES test_periodic.cpp LIBS wetgran_dem)
wetgran_add_test(test_pair_kernel SOURCES test_pairKernel.cpp LIBS wetgran_dem)
wetgran_add_test(test_determinism SOURCES test_determinism.cpp LIBS wetgran_dem)
wetgran_add_test(test_geometry SOURCES test_geometry.cpp LIBS wetgran_dem)
wetgran_add_test(test_history_order SOURCES test_history_order.cpp LIBS wetgran_dem)
wetgran_add_test(test_bridge_events SOURCES test_bridgeEvents.cpp LIBS wetgran_dem)
wetgran_add_test(test_confining_lid SOURCES test_confining_lid.cpp LIBS wetgran_dem_app)

# check and run agree, a failed start leaves nothing (issue 17 item 6): the real command
wetgran_add_test(test_check_run SOURCES test_check_run.cpp LIBS wetgran_dem_app)
add_dependencies(test_check_run wetgran-dem)
target_compile_definitions(test_check_run PRIVATE WETGRAN_DEM_EXE="$<TARGET_FILE:wetgran-dem>")

# large systems: stop within bounded wall time, memory refused up front (issue 17 item 5)
wetgran_add_test(test_run_limits SOURCES test_run_limits.cpp LIBS wetgran_dem_app)
add_dependencies(test_run_limits wetgran-dem)
target_compile_definitions(test_run_limits PRIVATE WETGRAN_DEM_EXE="$<TARGET_FILE:wetgran-dem>")
wetgran_add_test(test_neighbour_rebuild SOURCES test_neighbour_rebuild.cpp LIBS wetgran_dem)
