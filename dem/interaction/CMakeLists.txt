# dem/interaction: one file per contact law (Eq. 8-12), added to wetgran_dem.
target_sources(wetgran_dem PRIVATE willettFull.cpp contactDuration.cpp pairForceKernel.cpp)
