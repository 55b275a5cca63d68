# dem/geometry: split-bottom cell, rough walls, periodic boundaries; added to wetgran_dem.
target_sources(wetgran_dem PRIVATE periodicBoundary.cpp splitBottomCell.cpp particleRadius.cpp)
