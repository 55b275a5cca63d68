#include "bench/liggghtsData.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace wetgran::bench {
namespace {

[[noreturn]] void fail(const std::string& path, long line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

std::string trimmed(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

// Brings x into [low, low + length) and returns how many periods it was moved by.
int wrap(double& x, double low, double length) {
  const double periods = std::floor((x - low) / length);
  x -= periods * length;
  if (x >= low + length) x = low;  // rounding of x just below the upper end
  return static_cast<int>(periods);
}

}  // namespace

PeerPacking readLiggghtsData(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the LIGGGHTS data file");
  PeerPacking p;
  long declaredAtoms = -1;
  std::string text;
  long lineNo = 0;
  enum class Section { header, atoms, velocities, other } section = Section::header;
  std::unordered_map<std::uint64_t, std::size_t> slotOfId;
  std::size_t velocitiesRead = 0;

  // The first line is a title and is skipped, as LAMMPS does.
  std::getline(in, text);
  ++lineNo;
  while (std::getline(in, text)) {
    ++lineNo;
    const std::string line = trimmed(text.substr(0, text.find('#')));
    if (line.empty()) continue;
    std::istringstream fields(line);
    if (section == Section::header) {
      if (line.find("atoms") != std::string::npos && line.find("atom types") == std::string::npos) {
        fields >> declaredAtoms;
        continue;
      }
      if (line.find("xlo xhi") != std::string::npos) {
        fields >> p.boxLow.x() >> p.boxHigh.x();
        continue;
      }
      if (line.find("ylo yhi") != std::string::npos) {
        fields >> p.boxLow.y() >> p.boxHigh.y();
        continue;
      }
      if (line.find("zlo zhi") != std::string::npos) {
        fields >> p.boxLow.z() >> p.boxHigh.z();
        continue;
      }
    }
    // A section keyword is a line that starts with a letter.
    if (std::isalpha(static_cast<unsigned char>(line[0]))) {
      if (startsWith(line, "Atoms")) {
        // Newer write_data versions append the style as a comment ("Atoms # granular");
        // the column count checked per line is what guards against another style.
        section = Section::atoms;
      } else if (startsWith(line, "Velocities")) {
        section = Section::velocities;
      } else if (section == Section::header) {
        continue;  // other header keywords ("1 atom types" starts with a digit anyway)
      } else {
        section = Section::other;
      }
      continue;
    }
    if (section == Section::atoms) {
      std::uint64_t id = 0;
      int type = 0;
      double diameter = 0, density = 0;
      Vec3 x;
      if (!(fields >> id >> type >> diameter >> density >> x.x() >> x.y() >> x.z()))
        fail(path, lineNo,
             "expected 'atom-ID type diameter density x y z' (atom_style granular)");
      int ix = 0, iy = 0, iz = 0;
      fields >> ix >> iy >> iz;  // image flags are optional in a data file
      if (diameter <= 0 || density <= 0) fail(path, lineNo, "diameter and density must be > 0");
      if (!slotOfId.emplace(id, p.size()).second)
        fail(path, lineNo, "atom id " + std::to_string(id) + " appears twice");
      ix += wrap(x.x(), p.boxLow.x(), p.lengthX());
      p.id.push_back(id);
      p.diameter.push_back(diameter);
      p.density.push_back(density);
      p.position.push_back(x);
      p.imageX.push_back(ix);
      p.velocity.push_back(Vec3::Zero());
      p.angularVelocity.push_back(Vec3::Zero());
    } else if (section == Section::velocities) {
      std::uint64_t id = 0;
      Vec3 v, w;
      if (!(fields >> id >> v.x() >> v.y() >> v.z() >> w.x() >> w.y() >> w.z()))
        fail(path, lineNo, "expected 'atom-ID vx vy vz wx wy wz' (atom_style granular)");
      const auto slot = slotOfId.find(id);
      if (slot == slotOfId.end())
        fail(path, lineNo, "velocity of atom id " + std::to_string(id) + " that is not in Atoms");
      p.velocity[slot->second] = v;
      p.angularVelocity[slot->second] = w;
      ++velocitiesRead;
    }
  }
  if (p.size() == 0) throw std::runtime_error(path + ": no Atoms section");
  if (p.lengthX() <= 0 || p.boxHigh.y() <= p.boxLow.y() || p.boxHigh.z() <= p.boxLow.z())
    throw std::runtime_error(path + ": missing or empty xlo/xhi, ylo/yhi or zlo/zhi");
  if (declaredAtoms >= 0 && static_cast<std::size_t>(declaredAtoms) != p.size())
    throw std::runtime_error(path + ": header declares " + std::to_string(declaredAtoms) +
                             " atoms, the Atoms section has " + std::to_string(p.size()));
  if (velocitiesRead != 0 && velocitiesRead != p.size())
    throw std::runtime_error(path + ": Velocities section covers " +
                             std::to_string(velocitiesRead) + " of " + std::to_string(p.size()) +
                             " atoms");
  return p;
}

void writeLiggghtsData(const PeerPacking& p, const std::string& path, const std::string& title) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(tmp + ": cannot write");
    char line[512];
    out << title << "\n\n" << p.size() << " atoms\n1 atom types\n\n";
    for (int d = 0; d < 3; ++d) {
      static const char* names[] = {"xlo xhi", "ylo yhi", "zlo zhi"};
      std::snprintf(line, sizeof line, "%.16e %.16e %s\n", p.boxLow[d], p.boxHigh[d], names[d]);
      out << line;
    }
    out << "\nAtoms\n\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.position[i];
      std::snprintf(line, sizeof line, "%llu 1 %.16e %.16e %.16e %.16e %.16e %d 0 0\n",
                    static_cast<unsigned long long>(p.id[i]), p.diameter[i], p.density[i], x.x(),
                    x.y(), x.z(), p.imageX[i]);
      out << line;
    }
    out << "\nVelocities\n\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 &v = p.velocity[i], &w = p.angularVelocity[i];
      std::snprintf(line, sizeof line, "%llu %.16e %.16e %.16e %.16e %.16e %.16e\n",
                    static_cast<unsigned long long>(p.id[i]), v.x(), v.y(), v.z(), w.x(), w.y(),
                    w.z());
      out << line;
    }
    if (!out.flush()) throw std::runtime_error(tmp + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot rename " + tmp + " into place");
}

PeerPacking replicateAlongX(const PeerPacking& packing, int nrep) {
  if (nrep < 1) throw std::invalid_argument("replicateAlongX: nrep must be >= 1");
  const std::uint64_t maxId = *std::max_element(packing.id.begin(), packing.id.end());
  const double length = packing.lengthX();
  PeerPacking out;
  out.boxLow = packing.boxLow;
  out.boxHigh = packing.boxHigh;
  out.boxHigh.x() = packing.boxLow.x() + nrep * length;
  const std::size_t n = packing.size() * static_cast<std::size_t>(nrep);
  out.id.reserve(n);
  for (int k = 0; k < nrep; ++k) {
    for (std::size_t i = 0; i < packing.size(); ++i) {
      Vec3 x = packing.position[i];
      x.x() += (packing.imageX[i] + k) * length;  // unwrap, then shift to copy k
      wrap(x.x(), out.boxLow.x(), out.lengthX());
      out.id.push_back(packing.id[i] + static_cast<std::uint64_t>(k) * maxId);
      out.diameter.push_back(packing.diameter[i]);
      out.density.push_back(packing.density[i]);
      out.position.push_back(x);
      out.imageX.push_back(0);
      out.velocity.push_back(packing.velocity[i]);
      out.angularVelocity.push_back(packing.angularVelocity[i]);
    }
  }
  return out;
}

}  // namespace wetgran::bench
