#include "dem/coarse_graining/bondOrder.hpp"

#include <gsl/gsl_sf_legendre.h>

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <unordered_map>

namespace wetgran::dem::cg {

namespace {

constexpr int kL = 6;
constexpr double kConnected = 0.7;  // d_6 threshold of a connected bond
constexpr int kSolidBonds = 7;      // connected bonds of a solid-like particle

using Harmonics = std::array<std::complex<double>, kL + 1>;  // m = 0..6; m < 0 by symmetry

// Y_6m(theta, phi) for m = 0..6 of a unit vector, GSL's normalised Legendre functions.
void addHarmonics(const Vec3& u, Harmonics& q) {
  const double cosTheta = std::max(-1.0, std::min(1.0, u.z()));
  const double phi = std::atan2(u.y(), u.x());
  for (int m = 0; m <= kL; ++m)
    q[m] += gsl_sf_legendre_sphPlm(kL, m, cosTheta) * std::polar(1.0, m * phi);
}

// sum over m = -6..6 of a_m b_m*, with a_-m = (-1)^m a_m* (real for real arguments).
double dot(const Harmonics& a, const Harmonics& b) {
  double s = (a[0] * std::conj(b[0])).real();
  for (int m = 1; m <= kL; ++m) s += 2.0 * (a[m] * std::conj(b[m])).real();
  return s;
}

}  // namespace

BondOrder bondOrder(const Particles& p, const BondOrderSettings& settings) {
  const std::size_t n = p.size();
  double meanDiameter = 0.0;
  for (double r : p.radius) meanDiameter += 2.0 * r / double(n ? n : 1);
  const double cut = settings.cutOff > 0.0 ? settings.cutOff : 1.2 * meanDiameter;
  const double alpha = settings.sectorAngle;
  const bool sector = alpha > 0.0 && alpha < 2.0 * M_PI - 1e-12;

  // Candidate neighbours: the free particles and, in a sector, their images one period
  // either way, hashed on a grid of the cut-off.
  std::vector<Vec3> x;
  std::vector<std::size_t> owner;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.mobility[i] != Mobility::free) continue;
    x.push_back(p.position[i]);
    owner.push_back(i);
    if (!sector) continue;
    for (double t : {alpha, -alpha}) {
      const Vec3& y = p.position[i];
      x.emplace_back(std::cos(t) * y.x() - std::sin(t) * y.y(), std::sin(t) * y.x() + std::cos(t) * y.y(), y.z());
      owner.push_back(i);
    }
  }
  auto cellOf = [cut](double v) { return std::int64_t(std::floor(v / cut)); };
  auto key = [](std::int64_t a, std::int64_t b, std::int64_t c) {
    return ((a + (1 << 20)) << 42) ^ ((b + (1 << 20)) << 21) ^ (c + (1 << 20));
  };
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> grid;
  for (std::size_t k = 0; k < x.size(); ++k)
    grid[key(cellOf(x[k].x()), cellOf(x[k].y()), cellOf(x[k].z()))].push_back(std::uint32_t(k));

  std::vector<Harmonics> q(n, Harmonics{});
  std::vector<std::vector<std::size_t>> bonds(n);
  BondOrder out;
  out.q6.assign(n, std::numeric_limits<double>::quiet_NaN());
  out.neighbours.assign(n, 0);
  out.connectedBonds.assign(n, 0);
  out.solidLike.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (p.mobility[i] != Mobility::free) continue;
    const Vec3& xi = p.position[i];
    for (std::int64_t a = -1; a <= 1; ++a)
      for (std::int64_t b = -1; b <= 1; ++b)
        for (std::int64_t c = -1; c <= 1; ++c) {
          const auto it = grid.find(key(cellOf(xi.x()) + a, cellOf(xi.y()) + b, cellOf(xi.z()) + c));
          if (it == grid.end()) continue;
          for (std::uint32_t k : it->second) {
            const Vec3 rij = x[k] - xi;
            const double dist = rij.norm();
            if (owner[k] == i || dist >= cut || dist == 0.0) continue;
            addHarmonics(rij / dist, q[i]);
            bonds[i].push_back(owner[k]);
          }
        }
    out.neighbours[i] = int(bonds[i].size());
    if (bonds[i].empty()) continue;
    for (auto& v : q[i]) v /= double(bonds[i].size());
    out.q6[i] = std::sqrt(4.0 * M_PI / (2 * kL + 1) * dot(q[i], q[i]));
  }
  // |q_6(i)|, once per particle (each is read by all of its neighbours' bonds).
  std::vector<double> norm(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (!bonds[i].empty()) norm[i] = std::sqrt(dot(q[i], q[i]));
  for (std::size_t i = 0; i < n; ++i) {
    if (bonds[i].empty()) continue;
    for (std::size_t j : bonds[i]) {
      if (norm[i] > 0.0 && norm[j] > 0.0 && dot(q[i], q[j]) / (norm[i] * norm[j]) > kConnected)
        ++out.connectedBonds[i];
    }
    out.solidLike[i] = out.connectedBonds[i] >= kSolidBonds;
  }
  return out;
}

}  // namespace wetgran::dem::cg
