# Tests of the coarse-graining module (dem/coarse_graining); see tests/CMakeLists.txt
# for wetgran_add_test(). Every case runs in well under a second.
wetgran_add_test(test_coarse_graining
  SOURCES
    test_contactStress.cpp
    test_strainRate.cpp
    test_solidFraction.cpp
    test_conservation.cpp
    test_kernelAgreement.cpp
    test_shearBand.cpp
    test_shearBandVerdict.cpp
    test_bandResolution.cpp
    test_timeAverage.cpp
    test_blockAverage.cpp
    test_fieldsFile.cpp
    test_contactFields.cpp
  LIBS wetgran_coarse_graining)
target_link_libraries(test_coarse_graining PRIVATE hdf5::hdf5)  # test_fieldsFile reads as h5py would
# The engine's contact records across the periodic seam, deposited (issue 10, item 1).
wetgran_add_test(test_seam_stress SOURCES test_seamStress.cpp LIBS wetgran_coarse_graining wetgran_dem)
# Bond-orientational order q6 (issue 10 item 3): crystals against random packings.
wetgran_add_test(test_bond_order SOURCES test_bondOrder.cpp LIBS wetgran_coarse_graining wetgran_dem)
