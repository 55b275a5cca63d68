# Tests of the foam_solver module: see tests/CMakeLists.txt for wetgran_add_test().

# foam_solver/ models and cases/couetteViscometer (owner: the foam helper).
include(${CMAKE_CURRENT_SOURCE_DIR}/viscosityModels.cmake)

# cases/coreBoxFilling (owner: the core-box helper)
include(${CMAKE_CURRENT_SOURCE_DIR}/coreBox.cmake)
