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

// Root attributes that identify the file, as on every HDF5 file of a run (text, int64).
// Files without them are version 1 (before issue 17): readers still accept them.
inline constexpr char formatAttribute[] = "format", formatVersionAttribute[] = "formatVersion";
inline constexpr char format[] = "wetgran-fields";
// 2: format attributes, units on every dataset, integer counts, simulated times with
// the shear start recorded, /metadata name and runId, a temporal collection in the xdmf.
inline constexpr int formatVersion = 2;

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
// Contacts and liquid bridges per free particle (from each sample's contact records) and
// the bridge events per unit volume and time, and per unit volume and strain (counted by
// the engine between samples; NaN where not counted, metadata::bridgeEvents says why).
inline constexpr char coordinationNumber[] = "coordinationNumber", bridgesPerParticle[] = "bridgesPerParticle",
                      gapBridgeFraction[] = "gapBridgeFraction", bridgeFormationRate[] = "bridgeFormationRate",
                      bridgeRuptureRate[] = "bridgeRuptureRate",
                      bridgeFormationsPerStrain[] = "bridgeFormationsPerStrain",
                      bridgeRupturesPerStrain[] = "bridgeRupturesPerStrain";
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
// Version 2: the run's name and id (as in its snapshots and checkpoint), and the
// simulated time at which the shear began (timeStart, timeEnd are simulated times; the
// shear time of a sample is t - shearStartTime; version 1 stored shear times there).
inline constexpr char name[] = "name", runId[] = "runId", shearStartTime[] = "shearStartTime";
// Whether the bridge-event datasets hold numbers: "counted ..." or why they are NaN (text).
inline constexpr char bridgeEvents[] = "bridgeEvents";
}  // namespace metadata

// Every dataset carries a text attribute `units` (version 2): an SI unit, "1" for a
// dimensionless quantity, "-" for what is no quantity (bit sets, codes, node indices).
inline constexpr char unitsAttribute[] = "units";
struct DatasetUnit {
  const char* group;
  const char* name;
  const char* units;
};
inline constexpr std::array<DatasetUnit, 40> datasetUnits{{
    {cellsGroup, cell::r, "m"},          {cellsGroup, cell::z, "m"},
    {cellsGroup, cell::phi, "1"},        {cellsGroup, cell::gammadot, "1/s"},
    {cellsGroup, cell::tau, "Pa"},       {cellsGroup, cell::p, "Pa"},
    {cellsGroup, cell::eta, "Pa s"},     {cellsGroup, cell::I, "1"},
    {cellsGroup, cell::mu, "1"},         {cellsGroup, cell::count, "1"},
    {cellsGroup, cell::flags, "-"},      {cellsGroup, cell::volume, "m^3"},
    {cellsGroup, cell::omega, "rad/s"},  {cellsGroup, cell::u, "m/s"},
    {cellsGroup, cell::sigma, "Pa"},     {cellsGroup, cell::sigmaKinetic, "Pa"},
    {cellsGroup, cell::sigmaCapillary, "Pa"},
    {gridGroup, grid::rEdges, "m"},      {gridGroup, grid::zEdges, "m"},
    {shearBandGroup, band::z, "m"},      {shearBandGroup, band::Rc, "m"},
    {shearBandGroup, band::RcError, "m"}, {shearBandGroup, band::W, "m"},
    {shearBandGroup, band::WError, "m"}, {shearBandGroup, band::A, "1"},
    {shearBandGroup, band::AError, "1"}, {shearBandGroup, band::B, "1"},
    {shearBandGroup, band::BError, "1"}, {shearBandGroup, band::rmsResidual, "1"},
    {shearBandGroup, band::points, "1"}, {shearBandGroup, band::status, "-"},
    {xdmfGroup, xdmf::nodes, "m"},       {xdmfGroup, xdmf::quads, "-"},
    {cellsGroup, cell::coordinationNumber, "1"}, {cellsGroup, cell::bridgesPerParticle, "1"},
    {cellsGroup, cell::gapBridgeFraction, "1"},  {cellsGroup, cell::bridgeFormationRate, "1/(m^3 s)"},
    {cellsGroup, cell::bridgeRuptureRate, "1/(m^3 s)"},
    {cellsGroup, cell::bridgeFormationsPerStrain, "1/m^3"},
    {cellsGroup, cell::bridgeRupturesPerStrain, "1/m^3"},
}};

// A text attribute `description` on the datasets of contacts and bridges, which say in a
// sentence what is counted (docs/coarse-graining.md, "Contacts and liquid bridges").
inline constexpr char descriptionAttribute[] = "description";
struct DatasetDescription {
  const char* group;
  const char* name;
  const char* description;
};
inline constexpr std::array<DatasetDescription, 7> datasetDescriptions{{
    {cellsGroup, cell::coordinationNumber,
     "coordination number n_c: touching contacts (overlap > 0, with free or wall particles) per free particle, "
     "time-averaged with the weights of count"},
    {cellsGroup, cell::bridgesPerParticle,
     "liquid bridges per free particle (Eq. 12: touching, or across a gap s <= s_crit since their last contact), "
     "the paper's n_c,i; time-averaged with the weights of count"},
    {cellsGroup, cell::gapBridgeFraction,
     "fraction of the free particles' interacting pairs (touching, or bridged across a gap) that are bridges "
     "across a gap"},
    {cellsGroup, cell::bridgeFormationRate,
     "liquid bridges formed (at contact, Eq. 12) per unit volume and time, at the midpoint of the pair, between "
     "the first and the last sample"},
    {cellsGroup, cell::bridgeRuptureRate,
     "liquid bridges ruptured (gap beyond s_crit, Eq. 12) per unit volume and time, at the midpoint of the pair, "
     "between the first and the last sample"},
    {cellsGroup, cell::bridgeFormationsPerStrain, "bridgeFormationRate / gammadot: formed per unit volume and strain"},
    {cellsGroup, cell::bridgeRupturesPerStrain, "bridgeRuptureRate / gammadot: ruptured per unit volume and strain"},
}};

// The companions beside a fields file, named after it so that two fields files in one
// folder never share one: STEM.h5 has STEM.xdmf, STEM.cells.csv and STEM.shearBands.csv,
// except the run's own fields.h5, whose tables keep their names cells.csv and
// shearBands.csv (dem/coarse_graining/fieldsFile: csvPathFor, shearBandsCsvPathFor).
inline constexpr char defaultStem[] = "fields";
inline constexpr char cellsCsvName[] = "cells.csv";
inline constexpr char shearBandsCsvName[] = "shearBands.csv";

}  // namespace wetgran::fieldsLayout
