#pragma once
// The two text companions of fields.h5 (see fieldsFile.hpp): the XDMF description that
// lets ParaView open the HDF5 data, and the flat cells.csv table for the fitting layer.
#include <string>

#include "dem/coarse_graining/fields.hpp"

namespace wetgran::dem::cg {

// h5Name: the HDF5 file's name relative to the XDMF file (they lie side by side).
void writeFieldsXdmf(const std::string& path, const std::string& h5Name, const Fields& fields);

// Header r,z,phi,gammadot,tau,p,eta,I,mu,count,flags; non-finite values as "nan"/"inf".
void writeCellsCsv(const std::string& path, const Fields& fields);

// The shear-band fits (Eq. 21), one row per height:
// z,Rc,RcError,W,WError,A,AError,B,BError,rmsResidual,points,status.
void writeShearBandsCsv(const std::string& path, const Fields& fields);

}  // namespace wetgran::dem::cg
