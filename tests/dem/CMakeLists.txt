# Tests of the dem module: see tests/CMakeLists.txt for wetgran_add_test().

# dem/io and dem/config (owner: io helper)
wetgran_add_test(test_io_snapshot SOURCES test_io_snapshot.cpp LIBS wetgran_dem)

# physics of the engine (owner: engine helper)
wetgran_add_test(test_collision SOURCES test_collision.cpp LIBS wetgran_dem)
wetgran_add_test(test_capillary SOURCES test_capillary.cpp LIBS wetgran_dem)
wetgran_add_test(test_tangential SOURCES test_tangential.cpp LIBS wetgran_dem)
wetgran_add_test(test_periodic SOURCES test_periodic.cpp LIBS wetgran_dem)
wetgran_add_test(test_determinism SOURCES test_determinism.cpp LIBS wetgran_dem)
wetgran_add_test(test_geometry SOURCES test_geometry.cpp LIBS wetgran_dem)
