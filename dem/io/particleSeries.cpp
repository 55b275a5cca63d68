#include "dem/io/particleSeries.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "common/atomicWrite.hpp"

namespace wetgran::dem::io {

using common::writeAtomically;
using common::writeTextAtomically;

namespace fs = std::filesystem;

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "particleSeries writes little-endian VTK files; add byte swapping for this platform"
#endif

namespace {

// Collects the arrays of one .vtu as raw appended data: each block is a UInt64 byte
// count followed by the bytes (VTK XML, header_type="UInt64", encoding="raw").
class AppendedData {
 public:
  template <class T>
  std::size_t add(const std::vector<T>& values) {
    const std::size_t offset = bytes_.size();
    const std::uint64_t count = values.size() * sizeof(T);
    append(&count, sizeof count);
    if (count) append(values.data(), count);
    return offset;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  std::string bytes_;
};

std::vector<double> flatten(const std::vector<Vec3>& vectors) {
  std::vector<double> out;
  out.reserve(3 * vectors.size());
  for (const Vec3& v : vectors) out.insert(out.end(), {v.x(), v.y(), v.z()});
  return out;
}

std::string arrayTag(const char* type, const char* name, int components, std::size_t offset) {
  std::ostringstream tag;
  tag << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if (components > 1) tag << " NumberOfComponents=\"" << components << "\"";
  tag << " format=\"appended\" offset=\"" << offset << "\"/>\n";
  return tag.str();
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

}  // namespace

void writeParticleVtu(const std::string& path, const Snapshot& s) {
  const std::size_t n = s.size();
  std::vector<std::uint8_t> mobility(n);
  std::vector<double> omega(n), omegaRatio(n);
  for (std::size_t k = 0; k < n; ++k) {
    mobility[k] = static_cast<std::uint8_t>(s.mobility[k]);
    // omega = u_phi / r = (x v_y - y v_x) / (x^2 + y^2): angular velocity about z.
    const Vec3& x = s.position[k];
    const Vec3& v = s.velocity[k];
    const double r2 = x.x() * x.x() + x.y() * x.y();
    omega[k] = r2 > 0.0 ? (x.x() * v.y() - x.y() * v.x()) / r2 : 0.0;
    omegaRatio[k] = s.wallAngularVelocity != 0.0 ? omega[k] / s.wallAngularVelocity : 0.0;
  }
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t k = 0; k < n; ++k) {
    connectivity[k] = static_cast<std::int64_t>(k);
    offsets[k] = static_cast<std::int64_t>(k + 1);
  }
  const std::vector<std::uint8_t> cellTypes(n, 1);  // VTK_VERTEX

  AppendedData data;
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <FieldData>\n"
      << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
      << number(s.time) << "</DataArray>\n"
      << "      <DataArray type=\"Float64\" Name=\"ShearTime\" NumberOfTuples=\"1\" format=\"ascii\">"
      << number(s.shearTime) << "</DataArray>\n"
      << "      <DataArray type=\"Float64\" Name=\"Omega\" NumberOfTuples=\"1\" format=\"ascii\">"
      << number(s.wallAngularVelocity) << "</DataArray>\n"
      << "    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
      << "      <PointData Scalars=\"omega_over_Omega\" Vectors=\"velocity\">\n";
  xml << arrayTag("UInt64", "id", 1, data.add(s.id))
      << arrayTag("UInt8", "mobility", 1, data.add(mobility))
      << arrayTag("Float64", "radius", 1, data.add(s.radius))
      << arrayTag("Float64", "velocity", 3, data.add(flatten(s.velocity)))
      << arrayTag("Float64", "angular_velocity", 3, data.add(flatten(s.angularVelocity)))
      << arrayTag("Float64", "omega", 1, data.add(omega))
      << arrayTag("Float64", "omega_over_Omega", 1, data.add(omegaRatio));
  xml << "      </PointData>\n      <Points>\n"
      << arrayTag("Float64", "position", 3, data.add(flatten(s.position)))
      << "      </Points>\n      <Cells>\n"
      << arrayTag("Int64", "connectivity", 1, data.add(connectivity))
      << arrayTag("Int64", "offsets", 1, data.add(offsets))
      << arrayTag("UInt8", "types", 1, data.add(cellTypes))
      << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
      << "  <AppendedData encoding=\"raw\">\n   _";
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";

  writeAtomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << xml.str();
    out.write(data.bytes().data(), static_cast<std::streamsize>(data.bytes().size()));
    out << tail;
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write (disk full?)");
  });
}

ParticleSeries::ParticleSeries(std::string runFolder) : runFolder_(std::move(runFolder)) {}

void ParticleSeries::continueAfter(std::int64_t step) {
  entries_.clear();
  std::ifstream in(fs::path(runFolder_) / "particles.pvd");
  if (!in) return;
  const std::regex line(R"re(<DataSet timestep="([^"]+)"[^>]*file="([^"]+_([0-9]+)\.vtu)")re");
  std::string text;
  while (std::getline(in, text)) {
    std::smatch m;
    if (!std::regex_search(text, m, line)) continue;
    const std::int64_t entryStep = std::stoll(m[3].str());
    if (entryStep <= step) entries_.push_back(Entry{entryStep, std::stod(m[1].str()), m[2].str()});
  }
}

void ParticleSeries::write(const Snapshot& snapshot, std::int64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "particles/particles_%012lld.vtu", static_cast<long long>(step));
  fs::create_directories(fs::path(runFolder_) / "particles");
  writeParticleVtu((fs::path(runFolder_) / name).string(), snapshot);
  while (!entries_.empty() && entries_.back().step >= step) entries_.pop_back();
  entries_.push_back(Entry{step, snapshot.time, name});
  writeIndex();
}

void ParticleSeries::writeIndex() const {
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const Entry& e : entries_) {
    pvd << "    <DataSet timestep=\"" << number(e.time) << "\" part=\"0\" file=\"" << e.file
        << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  writeTextAtomically((fs::path(runFolder_) / "particles.pvd").string(), pvd.str());
}

}  // namespace wetgran::dem::io
