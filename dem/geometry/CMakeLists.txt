# dem/geometry: periodic boundaries, planar walls, particle radii; added to wetgran_dem.
target_sources(wetgran_dem PRIVATE periodicBoundary.cpp particleRadius.cpp)
