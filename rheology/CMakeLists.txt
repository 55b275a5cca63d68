# rheology/: the fitting layer (flow rules from DEM fields or rheometer data).
