# Tests of the foam_solver module: see tests/CMakeLists.txt for wetgran_add_test().
