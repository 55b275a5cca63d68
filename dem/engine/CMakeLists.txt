# dem/engine: the DEM engine (DemEngine), knowing nothing of any experiment; added to
# wetgran_dem.
target_sources(wetgran_dem PRIVATE
  demEngine.cpp
  engineSetUp.cpp
  listFrame.cpp
  particleOrder.cpp
  wallContacts.cpp
  threadRanges.cpp
  forceSums.cpp
  contactRecords.cpp)
