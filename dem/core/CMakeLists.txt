target_sources(wetgran_dem PRIVATE version.cpp)
