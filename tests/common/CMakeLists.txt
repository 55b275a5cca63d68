# Tests of common/ (the pieces dem/ and rheology/ share); see tests/CMakeLists.txt for
# wetgran_add_test().
wetgran_add_test(test_common SOURCES test_atomicWrite.cpp test_hdf5File.cpp LIBS wetgran_common hdf5::hdf5)
