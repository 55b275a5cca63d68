#include "dem/coarse_graining/fieldsFile.hpp"

#include <hdf5.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/coarse_graining/fieldsCompanions.hpp"
#include "dem/coarse_graining/kernel.hpp"
#include "dem/core/version.hpp"
#include "dem/io/atomicWrite.hpp"

namespace wetgran::dem::cg {

namespace {

// HDF5 prints its own error stack by default; we report errors ourselves, by file.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

class Writer {
 public:
  explicit Writer(std::string path) : path_(std::move(path)) {}

  void check(bool ok, const std::string& what) const {
    if (!ok) throw std::runtime_error("cannot write " + what + " to fields file '" + path_ + "'");
  }
  Handle group(hid_t parent, const char* name) const {
    Handle g(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    check(g.ok(), std::string("group ") + name);
    return g;
  }
  template <class T>
  void dataset(hid_t parent, const char* name, const T* data, std::size_t rows, std::size_t cols,
               hid_t fileType, hid_t memType) const {
    const hsize_t dims[2] = {rows, cols};
    Handle space(H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr), H5Sclose);
    Handle set(H5Dcreate2(parent, name, fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    check(set.ok(), std::string("dataset ") + name);
    if (rows * cols > 0) check(H5Dwrite(set.get(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0, name);
  }
  void doubles(hid_t parent, const char* name, const std::vector<double>& v, std::size_t cols = 1) const {
    dataset(parent, name, v.data(), v.size() / cols, cols, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  }
  void attribute(hid_t obj, const char* name, double value) const {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(obj, name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    check(a.ok() && H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value) >= 0, std::string("attribute ") + name);
  }
  void attribute(hid_t obj, const char* name, const std::string& text) const {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), text.empty() ? 1 : text.size());
    H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    const std::string stored = text.empty() ? std::string(1, '\0') : text;
    check(a.ok() && H5Awrite(a.get(), type.get(), stored.data()) >= 0, std::string("attribute ") + name);
  }

 private:
  std::string path_;
};

std::vector<double> column(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

// Row-major: rr, rphi, rz, phir, phiphi, phiz, zr, zphi, zz (XDMF's Tensor order).
std::vector<double> column(const std::vector<Mat3>& v) {
  std::vector<double> out;
  out.reserve(9 * v.size());
  for (const Mat3& m : v)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) out.push_back(m(a, b));
  return out;
}

template <class Get>
std::vector<double> bandColumn(const std::vector<ShearBandFit>& fits, Get get) {
  std::vector<double> out;
  for (const ShearBandFit& f : fits) out.push_back(get(f));
  return out;
}

// path: the temporary file being filled; shownPath: the file the user asked for.
void writeHdf5(const std::string& path, const std::string& shownPath, const Fields& f, const RunConfig& config) {
  QuietHdf5 quiet;
  const Writer w(shownPath);
  const CylindricalGrid& g = f.grid;
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw std::runtime_error("cannot create fields file '" + shownPath + "' (does its folder exist and is it writable?)");

  {
    Handle grid = w.group(file.get(), "grid");
    w.attribute(grid.get(), "rMin", g.rMin());
    w.attribute(grid.get(), "zMin", g.zMin());
    w.attribute(grid.get(), "radialCellSize", g.radialSize());
    w.attribute(grid.get(), "verticalCellSize", g.verticalSize());
    w.attribute(grid.get(), "radialCount", static_cast<double>(g.radialCount()));
    w.attribute(grid.get(), "verticalCount", static_cast<double>(g.verticalCount()));
    w.attribute(grid.get(), "sectorAngle", g.sectorAngle());
    w.attribute(grid.get(), "cellOrder", std::string("flat index = iz * radialCount + ir (r fastest)"));
    std::vector<double> rEdges, zEdges;
    for (std::size_t k = 0; k <= g.radialCount(); ++k) rEdges.push_back(g.rMin() + g.radialSize() * double(k));
    for (std::size_t k = 0; k <= g.verticalCount(); ++k) zEdges.push_back(g.zMin() + g.verticalSize() * double(k));
    w.doubles(grid.get(), "rEdges", rEdges);
    w.doubles(grid.get(), "zEdges", zEdges);
  }
  {
    Handle cells = w.group(file.get(), "cells");
    const hid_t c = cells.get();
    w.doubles(c, "r", f.r);
    w.doubles(c, "z", f.z);
    w.doubles(c, "phi", f.phi);
    w.doubles(c, "gammadot", f.gammadot);
    w.doubles(c, "tau", f.tau);
    w.doubles(c, "p", f.p);
    w.doubles(c, "eta", f.eta);
    w.doubles(c, "I", f.I);
    w.doubles(c, "mu", f.mu);
    w.doubles(c, "count", f.count);
    w.dataset(c, "flags", f.flags.data(), f.flags.size(), 1, H5T_STD_U32LE, H5T_NATIVE_UINT32);
    w.doubles(c, "volume", f.volume);
    w.doubles(c, "omega", f.omega);
    w.doubles(c, "u", column(f.velocity), 3);
    w.doubles(c, "sigma", column(f.stress), 9);
    w.doubles(c, "sigmaKinetic", column(f.kineticStress), 9);
    w.doubles(c, "sigmaCapillary", column(f.capillaryStress), 9);
  }
  {
    Handle band = w.group(file.get(), "shearBand");
    const hid_t b = band.get();
    const auto& s = f.shearBands;
    w.doubles(b, "z", bandColumn(s, [](const ShearBandFit& x) { return x.z; }));
    w.doubles(b, "Rc", bandColumn(s, [](const ShearBandFit& x) { return x.centre; }));
    w.doubles(b, "RcError", bandColumn(s, [](const ShearBandFit& x) { return x.errorCentre; }));
    w.doubles(b, "W", bandColumn(s, [](const ShearBandFit& x) { return x.width; }));
    w.doubles(b, "WError", bandColumn(s, [](const ShearBandFit& x) { return x.errorWidth; }));
    w.doubles(b, "A", bandColumn(s, [](const ShearBandFit& x) { return x.A; }));
    w.doubles(b, "AError", bandColumn(s, [](const ShearBandFit& x) { return x.errorA; }));
    w.doubles(b, "B", bandColumn(s, [](const ShearBandFit& x) { return x.B; }));
    w.doubles(b, "BError", bandColumn(s, [](const ShearBandFit& x) { return x.errorB; }));
    w.doubles(b, "rmsResidual", bandColumn(s, [](const ShearBandFit& x) { return x.rmsResidual; }));
    std::vector<std::uint32_t> points, status;
    for (const ShearBandFit& x : s) {
      points.push_back(static_cast<std::uint32_t>(x.points));
      status.push_back(static_cast<std::uint32_t>(x.status));
    }
    w.dataset(b, "points", points.data(), points.size(), 1, H5T_STD_U32LE, H5T_NATIVE_UINT32);
    w.dataset(b, "status", status.data(), status.size(), 1, H5T_STD_U32LE, H5T_NATIVE_UINT32);
  }
  {
    // The mesh ParaView draws: cell corners in the r-z plane (x = r, y = z, 0).
    Handle mesh = w.group(file.get(), "xdmf");
    const std::size_t nr = g.radialCount(), nz = g.verticalCount();
    std::vector<double> nodes;
    for (std::size_t iz = 0; iz <= nz; ++iz)
      for (std::size_t ir = 0; ir <= nr; ++ir)
        nodes.insert(nodes.end(), {g.rMin() + g.radialSize() * double(ir), g.zMin() + g.verticalSize() * double(iz), 0.0});
    std::vector<std::int32_t> quads;
    for (std::size_t iz = 0; iz < nz; ++iz)
      for (std::size_t ir = 0; ir < nr; ++ir) {
        const auto n0 = static_cast<std::int32_t>(iz * (nr + 1) + ir);
        const auto n1 = static_cast<std::int32_t>(n0 + nr + 1);
        quads.insert(quads.end(), {n0, n0 + 1, n1 + 1, n1});
      }
    w.doubles(mesh.get(), "nodes", nodes, 3);
    w.dataset(mesh.get(), "quads", quads.data(), quads.size() / 4, 4, H5T_STD_I32LE, H5T_NATIVE_INT32);
  }
  {
    Handle meta = w.group(file.get(), "metadata");
    const hid_t m = meta.get();
    w.attribute(m, "config", config.sourceText);
    w.attribute(m, "configFile", config.sourceFile);
    w.attribute(m, "version", versionString());
    w.attribute(m, "timeStart", f.timeStart);
    w.attribute(m, "timeEnd", f.timeEnd);
    w.attribute(m, "samples", static_cast<double>(f.samples));
    w.attribute(m, "averagingStart", config.averaging.start);
    w.attribute(m, "averagingEnd", config.averaging.end);
    w.attribute(m, "averagingInterval", config.averaging.interval);
    w.attribute(m, "kernel", std::string(kernelName(config.averaging.kernel)));
    w.attribute(m, "kernelWidth", config.averaging.kernelWidth);
    w.attribute(m, "particleDiameter", f.particleDiameter);
    w.attribute(m, "particleDensity", f.particleDensity);
    w.attribute(m, "angularVelocity", f.angularVelocity);
    w.attribute(m, "innerRadius", config.cell.innerRadius);
    w.attribute(m, "outerRadius", config.cell.outerRadius);
    w.attribute(m, "stressSign", std::string("compressive positive: sigma = (sum m v'v' - sum f_ij (x) l_ij) / V"));
    w.attribute(m, "tensorOrder", std::string("row-major in the local basis (r, phi, z)"));
  }
  if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("cannot flush fields file '" + shownPath + "'");
}

// ---- reading ----------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("fields file '" + path_ + "': " + what);
  }
  std::vector<double> doubles(hid_t file, const std::string& name, std::size_t expected) const {
    Handle set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.ok()) fail("missing dataset " + name);
    Handle space(H5Dget_space(set.get()), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 0 || static_cast<std::size_t>(n) != expected)
      fail("dataset " + name + " has " + std::to_string(n) + " values, expected " + std::to_string(expected));
    std::vector<double> v(expected);
    if (expected > 0 && H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail("cannot read dataset " + name);
    return v;
  }
  std::vector<std::uint32_t> unsigneds(hid_t file, const std::string& name, std::size_t expected) const {
    const std::vector<double> d = doubles(file, name, expected);  // HDF5 converts on read
    return std::vector<std::uint32_t>(d.begin(), d.end());
  }
  double attribute(hid_t file, const char* object, const char* name) const {
    Handle a(H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    double v = 0.0;
    if (!a.ok() || H5Aread(a.get(), H5T_NATIVE_DOUBLE, &v) < 0)
      fail(std::string("missing attribute ") + object + "/" + name);
    return v;
  }
  std::string text(hid_t file, const char* object, const char* name) const {
    Handle a(H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.ok()) fail(std::string("missing attribute ") + object + "/" + name);
    Handle type(H5Aget_type(a.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
      fail(std::string("attribute ") + object + "/" + name + " is not a fixed-length string");
    std::string s(H5Tget_size(type.get()), '\0');
    if (H5Aread(a.get(), type.get(), s.data()) < 0) fail(std::string("cannot read attribute ") + name);
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }

 private:
  std::string path_;
};

Handle openForReading(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("fields file '" + path + "' does not exist");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw std::runtime_error("fields file '" + path + "' is not a readable HDF5 file (truncated?)");
  return file;
}

}  // namespace

std::string xdmfPathFor(const std::string& h5Path) {
  return std::filesystem::path(h5Path).replace_extension(".xdmf").string();
}

std::string csvPathFor(const std::string& h5Path) {
  return (std::filesystem::path(h5Path).parent_path() / "cells.csv").string();
}

std::string shearBandsCsvPathFor(const std::string& h5Path) {
  return (std::filesystem::path(h5Path).parent_path() / "shearBands.csv").string();
}

void writeFields(const std::string& h5Path, const Fields& fields, const RunConfig& config) {
  io::writeAtomically(h5Path, [&](const std::string& tmp) { writeHdf5(tmp, h5Path, fields, config); });
  writeFieldsXdmf(xdmfPathFor(h5Path), std::filesystem::path(h5Path).filename().string(), fields);
  writeCellsCsv(csvPathFor(h5Path), fields);
  writeShearBandsCsv(shearBandsCsvPathFor(h5Path), fields);
}

Fields readFields(const std::string& path) {
  QuietHdf5 quiet;
  const Reader rd(path);
  Handle file = openForReading(path);
  const hid_t h = file.get();
  const CylindricalGrid grid(rd.attribute(h, "grid", "rMin"), rd.attribute(h, "grid", "radialCellSize"),
                             static_cast<std::size_t>(rd.attribute(h, "grid", "radialCount")),
                             rd.attribute(h, "grid", "zMin"), rd.attribute(h, "grid", "verticalCellSize"),
                             static_cast<std::size_t>(rd.attribute(h, "grid", "verticalCount")),
                             rd.attribute(h, "grid", "sectorAngle"));
  Fields f(grid);
  const std::size_t n = grid.size();
  f.samples = static_cast<std::size_t>(rd.attribute(h, "metadata", "samples"));
  f.timeStart = rd.attribute(h, "metadata", "timeStart");
  f.timeEnd = rd.attribute(h, "metadata", "timeEnd");
  f.angularVelocity = rd.attribute(h, "metadata", "angularVelocity");
  f.particleDiameter = rd.attribute(h, "metadata", "particleDiameter");
  f.particleDensity = rd.attribute(h, "metadata", "particleDensity");
  f.phi = rd.doubles(h, "/cells/phi", n);
  f.count = rd.doubles(h, "/cells/count", n);
  f.gammadot = rd.doubles(h, "/cells/gammadot", n);
  f.tau = rd.doubles(h, "/cells/tau", n);
  f.p = rd.doubles(h, "/cells/p", n);
  f.eta = rd.doubles(h, "/cells/eta", n);
  f.I = rd.doubles(h, "/cells/I", n);
  f.mu = rd.doubles(h, "/cells/mu", n);
  f.omega = rd.doubles(h, "/cells/omega", n);
  f.flags = rd.unsigneds(h, "/cells/flags", n);
  const std::vector<double> u = rd.doubles(h, "/cells/u", 3 * n);
  const std::vector<double> s = rd.doubles(h, "/cells/sigma", 9 * n);
  const std::vector<double> sk = rd.doubles(h, "/cells/sigmaKinetic", 9 * n);
  const std::vector<double> sc = rd.doubles(h, "/cells/sigmaCapillary", 9 * n);
  for (std::size_t c = 0; c < n; ++c) {
    f.velocity[c] = Vec3(u[3 * c], u[3 * c + 1], u[3 * c + 2]);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        f.stress[c](a, b) = s[9 * c + 3 * a + b];
        f.kineticStress[c](a, b) = sk[9 * c + 3 * a + b];
        f.capillaryStress[c](a, b) = sc[9 * c + 3 * a + b];
      }
  }
  const std::size_t rows = grid.verticalCount();
  const auto z = rd.doubles(h, "/shearBand/z", rows), rc = rd.doubles(h, "/shearBand/Rc", rows),
             rce = rd.doubles(h, "/shearBand/RcError", rows), w = rd.doubles(h, "/shearBand/W", rows),
             we = rd.doubles(h, "/shearBand/WError", rows), a = rd.doubles(h, "/shearBand/A", rows),
             ae = rd.doubles(h, "/shearBand/AError", rows), b = rd.doubles(h, "/shearBand/B", rows),
             be = rd.doubles(h, "/shearBand/BError", rows), rms = rd.doubles(h, "/shearBand/rmsResidual", rows);
  const auto points = rd.unsigneds(h, "/shearBand/points", rows), status = rd.unsigneds(h, "/shearBand/status", rows);
  for (std::size_t k = 0; k < rows; ++k) {
    ShearBandFit fit;
    fit.z = z[k];
    fit.points = points[k];
    fit.status = static_cast<ShearBandStatus>(status[k]);
    fit.centre = rc[k];
    fit.errorCentre = rce[k];
    fit.width = w[k];
    fit.errorWidth = we[k];
    fit.A = a[k];
    fit.errorA = ae[k];
    fit.B = b[k];
    fit.errorB = be[k];
    fit.rmsResidual = rms[k];
    f.shearBands.push_back(fit);
  }
  return f;
}

std::string readFieldsConfigText(const std::string& path) {
  QuietHdf5 quiet;
  const Reader rd(path);
  Handle file = openForReading(path);
  return rd.text(file.get(), "metadata", "config");
}

}  // namespace wetgran::dem::cg
