# Tests of the coarse_graining module: see tests/CMakeLists.txt for wetgran_add_test().
