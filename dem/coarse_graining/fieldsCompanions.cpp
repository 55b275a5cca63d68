#include "dem/coarse_graining/fieldsCompanions.hpp"

#include <cmath>
#include <sstream>

#include "common/atomicWrite.hpp"
#include "common/fieldsLayout.hpp"

namespace wetgran::dem::cg {

namespace {
namespace layout = fieldsLayout;
namespace c = fieldsLayout::cell;

// "a,b,c\n" from a layout's column list.
template <class Columns>
std::string header(const Columns& columns) {
  std::string line;
  for (const char* name : columns) line += (line.empty() ? "" : ",") + std::string(name);
  return line + "\n";
}

// One spelling for missing values whatever the sign bit: "nan" (strtod, pandas, gnuplot
// and std::stod all read it).
std::ostream& putNumber(std::ostream& out, double v) { return std::isnan(v) ? out << "nan" : out << v; }

// Times with all their digits, so that the time matches the .pvd's.
std::string xdmfNumber(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void attribute(std::ostream& out, const std::string& h5, const char* name, const char* type, std::size_t n,
               std::size_t components, const char* numberType = "Float", int precision = 8) {
  out << "      <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"Cell\">\n"
      << "        <DataItem Dimensions=\"" << n;
  if (components > 1) out << " " << components;
  out << "\" NumberType=\"" << numberType << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5
      << ":" << layout::cellsGroup << "/" << name << "</DataItem>\n"
      << "      </Attribute>\n";
}
}  // namespace

void writeFieldsXdmf(const std::string& path, const std::string& h5, const Fields& f) {
  const CylindricalGrid& g = f.grid;
  const std::size_t n = g.size(), nodes = (g.radialCount() + 1) * (g.verticalCount() + 1);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" ?>\n"
      << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<!-- wetgran coarse-grained fields: cells of the (r, z) grid drawn in the x-y plane (x = r, y = z);\n"
      << "     vectors and tensors in the local basis (r, phi, z). Layout: docs/file-formats.md. -->\n"
      << "<!-- Time: simulated time [s] of the last sample, the clock of particles.pvd; the shear\n"
      << "     began at " << f.shearStartTime << " s. -->\n"
      << "<Xdmf Version=\"2.0\">\n  <Domain>\n"
      // A temporal collection of one grid: ParaView's Xdmf3 readers report a time step
      // only for a grid inside such a collection (the Xdmf 2 reader accepts both).
      << "   <Grid Name=\"fieldsSeries\" GridType=\"Collection\" CollectionType=\"Temporal\">\n"
      << "    <Grid Name=\"fields\" GridType=\"Uniform\">\n"
      << "      <Time TimeType=\"Single\" Value=\"" << xdmfNumber(f.timeEnd) << "\"/>\n"
      << "      <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << n << "\">\n"
      << "        <DataItem Dimensions=\"" << n << " 4\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5
      << ":" << layout::xdmfGroup << "/" << layout::xdmf::quads << "</DataItem>\n      </Topology>\n"
      << "      <Geometry GeometryType=\"XYZ\">\n"
      << "        <DataItem Dimensions=\"" << nodes << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
      << ":" << layout::xdmfGroup << "/" << layout::xdmf::nodes << "</DataItem>\n      </Geometry>\n";
  for (const char* name : {c::phi, c::gammadot, c::tau, c::p, c::eta, c::I, c::mu, c::count, c::omega, c::volume})
    attribute(out, h5, name, "Scalar", n, 1);
  for (const auto* described : {&layout::cellErrorDatasets, &layout::contactDatasets})
    for (const layout::DescribedDataset& d : *described) attribute(out, h5, d.dataset.name, "Scalar", n, 1);
  attribute(out, h5, c::flags, "Scalar", n, 1, "UInt", 4);
  attribute(out, h5, c::u, "Vector", n, 3);
  attribute(out, h5, c::sigma, "Tensor", n, 9);
  attribute(out, h5, c::sigmaKinetic, "Tensor", n, 9);
  attribute(out, h5, c::sigmaCapillary, "Tensor", n, 9);
  out << "    </Grid>\n   </Grid>\n  </Domain>\n</Xdmf>\n";
  common::writeTextAtomically(path, out.str());
}

void writeCellsCsv(const std::string& path, const Fields& f) {
  std::ostringstream out;
  out.precision(10);
  auto put = [&out](double v) -> std::ostream& { return putNumber(out, v); };
  out << header(layout::tableColumns);  // r,z,phi,gammadot,tau,p,eta,I,mu,count,flags
  for (std::size_t c = 0; c < f.grid.size(); ++c) {
    for (double v : {f.r[c], f.z[c], f.phi[c], f.gammadot[c], f.tau[c], f.p[c], f.eta[c], f.I[c], f.mu[c], f.count[c]})
      put(v) << ',';
    out << f.flags[c] << '\n';
  }
  common::writeTextAtomically(path, out.str());
}

void writeShearBandsCsv(const std::string& path, const Fields& f) {
  std::ostringstream out;
  out.precision(10);
  // z,Rc,RcError,W,WError,A,AError,B,BError,rmsResidual,points,status,
  // WCorrected,WCorrectedError,centreStrainRateRatio,resolution
  out << header(layout::shearBandColumns);
  for (std::size_t k = 0; k < f.shearBands.size(); ++k) {
    const ShearBandFit& b = f.shearBands[k];
    for (double v : {b.z, b.centre, b.errorCentre, b.width, b.errorWidth, b.A, b.errorA, b.B, b.errorB, b.rmsResidual})
      putNumber(out, v) << ',';
    out << b.points << ',' << static_cast<int>(b.status);
    const BandResolution& res = f.bandResolution.at(k);
    for (double v : {res.correctedWidth, res.correctedWidthError, res.centreStrainRateRatio}) putNumber(out << ',', v);
    out << ',' << res.status << '\n';
  }
  common::writeTextAtomically(path, out.str());
}

}  // namespace wetgran::dem::cg
