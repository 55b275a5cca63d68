# Tests of the rheology module: see tests/CMakeLists.txt for wetgran_add_test().
