# foam_solver/: OpenFOAM v1912 viscosity models. Optional: the rest of wetgran builds without OpenFOAM.
# WETGRAN_OPENFOAM=AUTO builds it where scripts/setup.sh --openfoam has installed OpenFOAM and its headers.
