# dem/coarse_graining: adds its sources to wetgran_dem (see dem/CMakeLists.txt).
