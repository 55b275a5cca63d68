#include "bench/peerInput.hpp"

#include <cmath>

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace wetgran::bench {
namespace {

// Replaces ${name} by the variable's value, as LIGGGHTS does before parsing a line.
std::string substitute(std::string line, const std::map<std::string, std::string>& vars) {
  for (std::size_t at = line.find("${"); at != std::string::npos; at = line.find("${", at)) {
    const std::size_t end = line.find('}', at);
    if (end == std::string::npos) break;
    const auto var = vars.find(line.substr(at + 2, end - at - 2));
    if (var == vars.end()) {
      at = end;
      continue;
    }
    line.replace(at, end - at + 1, var->second);
  }
  return line;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

double bound(const std::string& w) {
  if (w == "INF") return std::numeric_limits<double>::infinity();
  if (w == "-INF") return -std::numeric_limits<double>::infinity();
  return std::stod(w);
}

}  // namespace

LiggghtsInput::LiggghtsInput(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the LIGGGHTS input");
  std::string raw;
  std::string line;
  while (std::getline(in, raw)) {
    raw = raw.substr(0, raw.find('#'));
    raw.erase(raw.find_last_not_of(" \t\r") + 1);  // npos + 1 == 0 empties a blank line
    // A trailing '&' continues the command on the next line.
    if (!raw.empty() && raw.back() == '&') {
      line += raw.substr(0, raw.size() - 1) + " ";
      continue;
    }
    line += raw;
    const std::vector<std::string> w = words(substitute(line, variables_));
    line.clear();
    if (w.empty()) continue;
    try {
      if (w[0] == "variable" && w.size() >= 4 && (w[2] == "index" || w[2] == "equal")) {
        variables_.emplace(w[1], w[3]);  // like LIGGGHTS: the first definition wins
      } else if (w[0] == "timestep" && w.size() >= 2) {
        numbers_["timestep"] = std::stod(w[1]);
      } else if (w[0] == "fix" && w.size() >= 6 && w[3] == "property/global") {
        // "peratomtypepair 1 VALUE", "peratomtype VALUE", "scalar VALUE": one atom type
        numbers_[w[4]] = std::stod(w.back());
      } else if (w[0] == "fix" && w.size() >= 5 && w[3] == "gravity") {
        numbers_["gravity"] = std::stod(w[4]);
      } else if (w[0] == "fix" && w.size() >= 5 && w[3] == "viscous") {
        numbers_["viscous"] = std::stod(w[4]);
      } else if (w[0] == "region" && w.size() >= 9 && w[2] == "block") {
        std::vector<double> b;
        for (int k = 3; k < 9; ++k) b.push_back(bound(w[k]));
        regions_[w[1]] = b;
      }
    } catch (const std::exception&) {
      throw std::runtime_error(path + ": cannot read a number in '" + raw + "'");
    }
  }
}

bool LiggghtsInput::has(const std::string& key) const {
  return numbers_.count(key) || variables_.count(key);
}

double LiggghtsInput::number(const std::string& key) const {
  if (const auto f = numbers_.find(key); f != numbers_.end()) return f->second;
  if (const auto v = variables_.find(key); v != variables_.end()) {
    try {
      return std::stod(v->second);
    } catch (const std::exception&) {
      throw std::runtime_error(path_ + ": variable '" + key + "' is not a number");
    }
  }
  throw std::runtime_error(path_ + ": the peer system needs '" + key +
                           "', which this input does not set");
}

std::vector<double> LiggghtsInput::region(const std::string& name) const {
  if (const auto r = regions_.find(name); r != regions_.end()) return r->second;
  throw std::runtime_error(path_ + ": the peer system needs 'region " + name + " block ...'");
}

PeerParameters readContactAndBox(const LiggghtsInput& in) {
  PeerParameters p;
  p.normalStiffness = in.number("kn");
  p.tangentialStiffness = in.number("kt");
  p.normalDamping = in.number("gamman_abs");
  p.tangentialDamping = in.number("gammat_abs");
  p.frictionCoefficient = in.number("coefficientFriction");
  p.timeStep = in.number("timestep");
  p.gravity = in.number("gravity");
  p.skin = in.number("skin");
  p.widthY = in.number("Ly");
  return p;
}

PeerParameters readPeerParameters(const std::string& path) {
  const LiggghtsInput in(path);
  PeerParameters p = readContactAndBox(in);
  p.splitY = in.number("ys");
  p.bottomLayerTop = in.region("rbot")[5];
  p.shearVelocity = in.number("U");
  // The wet variant (in.bench_wet, cohesion easo/capillary/viscous).
  if (in.has("surfaceLiquidContentInitial")) {
    p.wet = true;
    p.surfaceTension = in.number("surfaceTension");
    p.contactAngle = in.number("contactAngle");
    p.liquidContentPercent = in.number("surfaceLiquidContentInitial");
  }
  return p;
}

double peerBridgeVolume(const PeerParameters& p, double radius) {
  return 0.05 * 2.0 * p.liquidContentPercent / 100.0 * 4.0 / 3.0 * M_PI * radius * radius * radius;
}

}  // namespace wetgran::bench
