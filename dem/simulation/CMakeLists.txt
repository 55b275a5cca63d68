# dem/simulation: the generic DEM layer and the split-bottom protocol; added to wetgran_dem.
target_sources(wetgran_dem PRIVATE demSystem.cpp simulation.cpp capillaryValidation.cpp)
