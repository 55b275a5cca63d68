# Tests of the dem module: see tests/CMakeLists.txt for wetgran_add_test().
