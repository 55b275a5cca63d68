#pragma once
// The layout of the coarse-grained fields file, declared once for its writer
// (dem/coarse_graining/fieldsFile, fieldsCompanions) and its reader
// (rheology/readers/cellTableHdf5, cellTableCsv): group, dataset and attribute names
// and the flag bits. docs/file-formats.md, "Coarse-grained fields", is the contract in
// words; a name changed here changes both sides at once, so they cannot drift apart.
#include <array>
#include <cstdint>
#include <string>

namespace wetgran::fieldsLayout {

// Groups of fields.h5.
inline constexpr char gridGroup[] = "/grid";
inline constexpr char cellsGroup[] = "/cells";
inline constexpr char shearBandGroup[] = "/shearBand";
inline constexpr char xdmfGroup[] = "/xdmf";
inline constexpr char metadataGroup[] = "/metadata";

// "/group/name".
inline std::string in(const char* group, const char* name) { return std::string(group) + "/" + name; }

// Datasets of /cells: one value (or row) per cell, in the grid's order (r fastest).
namespace cell {
inline constexpr char r[] = "r", z[] = "z", phi[] = "phi", gammadot[] = "gammadot", tau[] = "tau",
                      p[] = "p", eta[] = "eta", I[] = "I", mu[] = "mu", count[] = "count",
                      flags[] = "flags";  // uint32, CellFlag bits
inline constexpr char volume[] = "volume", omega[] = "omega";
inline constexpr char u[] = "u";  // n x 3
inline constexpr char sigma[] = "sigma", sigmaKinetic[] = "sigmaKinetic",
                      sigmaCapillary[] = "sigmaCapillary";  // n x 9, row-major
}  // namespace cell

// The flat table the fitting layer reads: these /cells datasets, and cells.csv's
// header in this order.
inline constexpr std::array<const char*, 11> tableColumns{cell::r,   cell::z,  cell::phi, cell::gammadot,
                                                          cell::tau, cell::p,  cell::eta, cell::I,
                                                          cell::mu,  cell::count, cell::flags};

// Flag bits of a cell. Flagged cells stay in the output; the fit leaves them out.
enum CellFlag : std::uint32_t {
  tooFewParticles = 1u,  // time-averaged count below averaging.minParticles
  lowStrainRate = 2u,    // gammadot below averaging.minStrainRate (quasi-static)
  wallLayer = 4u,        // centre closer than averaging.wallExclusion to a wall
  notFinite = 8u,        // some field of the cell is NaN or infinite
};

// Attributes and datasets of /grid.
namespace grid {
inline constexpr char rMin[] = "rMin", zMin[] = "zMin", radialCellSize[] = "radialCellSize",
                      verticalCellSize[] = "verticalCellSize", radialCount[] = "radialCount",
                      verticalCount[] = "verticalCount", sectorAngle[] = "sectorAngle",
                      cellOrder[] = "cellOrder", rEdges[] = "rEdges", zEdges[] = "zEdges";
}  // namespace grid

// Datasets of /shearBand (one per row of cells), and shearBands.csv's header in this order.
namespace band {
inline constexpr char z[] = "z", Rc[] = "Rc", RcError[] = "RcError", W[] = "W", WError[] = "WError",
                      A[] = "A", AError[] = "AError", B[] = "B", BError[] = "BError",
                      rmsResidual[] = "rmsResidual", points[] = "points", status[] = "status";
}  // namespace band
inline constexpr std::array<const char*, 12> shearBandColumns{
    band::z, band::Rc, band::RcError, band::W,           band::WError, band::A,
    band::AError, band::B, band::BError, band::rmsResidual, band::points, band::status};

// Datasets of /xdmf: the mesh fields.xdmf draws.
namespace xdmf {
inline constexpr char nodes[] = "nodes", quads[] = "quads";
}  // namespace xdmf

// Attributes of /metadata (text attributes are fixed-length ASCII).
namespace metadata {
inline constexpr char config[] = "config", configFile[] = "configFile", version[] = "version",
                      timeStart[] = "timeStart", timeEnd[] = "timeEnd", samples[] = "samples",
                      averagingStart[] = "averagingStart", averagingEnd[] = "averagingEnd",
                      averagingInterval[] = "averagingInterval", kernel[] = "kernel",
                      kernelWidth[] = "kernelWidth", particleDiameter[] = "particleDiameter",
                      particleDensity[] = "particleDensity", angularVelocity[] = "angularVelocity",
                      innerRadius[] = "innerRadius", outerRadius[] = "outerRadius",
                      stressSign[] = "stressSign", tensorOrder[] = "tensorOrder";
}  // namespace metadata

// The companions beside fields.h5.
inline constexpr char cellsCsvName[] = "cells.csv";
inline constexpr char shearBandsCsvName[] = "shearBands.csv";

}  // namespace wetgran::fieldsLayout
