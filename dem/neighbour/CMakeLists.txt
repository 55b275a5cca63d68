# dem/neighbour: linked cells, Verlet list, contact history; added to wetgran_dem.
target_sources(wetgran_dem PRIVATE neighbourList.cpp contactHistory.cpp)
