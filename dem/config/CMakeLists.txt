# dem/config: the TOML reader and writer of RunConfig (parameters.hpp), validated
# against one list of keys (configKeys).
target_sources(wetgran_dem PRIVATE
  configKeys.cpp
  configReader.cpp
  configWriter.cpp)
