# dem/app: adds its sources to wetgran_dem (see dem/CMakeLists.txt).
