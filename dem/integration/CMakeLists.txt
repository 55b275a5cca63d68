# dem/integration: time integration of Eq. 4-5; added to wetgran_dem.
target_sources(wetgran_dem PRIVATE velocityVerlet.cpp)
