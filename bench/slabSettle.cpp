#include "bench/slabSettle.hpp"

#include <cmath>
#include <ostream>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include "bench/liggghtsData.hpp"
#include "bench/peerInput.hpp"
#include "bench/peerSlab.hpp"
#include "dem/engine/demEngine.hpp"

namespace wetgran::bench {
namespace {

// Random sequential insertion of non-overlapping spheres of one diameter with their
// centres in [lo + R, hi - R] (LIGGGHTS' insert/pack with all_in and overlapcheck),
// checked on a grid of cells one diameter wide.
std::vector<Vec3> insertNonOverlapping(std::size_t n, double diameter, const std::vector<double>& box,
                                       std::mt19937_64& rng) {
  const double r = 0.5 * diameter;
  std::uniform_real_distribution<double> ux(box[0] + r, box[1] - r), uy(box[2] + r, box[3] - r),
      uz(box[4] + r, box[5] - r);
  auto cellOf = [&](const Vec3& x, int d) { return long(std::floor((x[d] - box[2 * d]) / diameter)); };
  auto key = [](long i, long j, long k) { return (i * 4096 + j) * 4096 + k; };
  std::unordered_map<long, std::vector<std::size_t>> grid;
  std::vector<Vec3> placed;
  placed.reserve(n);
  const std::size_t maxTries = 1000 * n + 100000;
  for (std::size_t tries = 0; placed.size() < n; ++tries) {
    if (tries > maxTries)
      throw std::runtime_error("settle: could place only " + std::to_string(placed.size()) +
                               " of " + std::to_string(n) + " particles in the insertion region");
    const Vec3 x(ux(rng), uy(rng), uz(rng));
    const long ci = cellOf(x, 0), cj = cellOf(x, 1), ck = cellOf(x, 2);
    bool free = true;
    for (long i = ci - 1; i <= ci + 1 && free; ++i)
      for (long j = cj - 1; j <= cj + 1 && free; ++j)
        for (long k = ck - 1; k <= ck + 1 && free; ++k) {
          const auto cell = grid.find(key(i, j, k));
          if (cell == grid.end()) continue;
          for (std::size_t q : cell->second)
            if ((placed[q] - x).squaredNorm() < diameter * diameter) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    grid[key(ci, cj, ck)].push_back(placed.size());
    placed.push_back(x);
  }
  return placed;
}

}  // namespace

std::string settleSlabWithWetgran(const std::string& inSettlePath, const std::string& dataPath,
                                  std::ostream& progress) {
  const LiggghtsInput in(inSettlePath);
  PeerParameters peer = readContactAndBox(in);
  // No glued bottom and no drive while settling: every particle is free.
  peer.bottomLayerTop = -1.0;
  peer.splitY = 0.0;
  peer.shearVelocity = 0.0;
  const auto n = std::size_t(in.number("N"));
  const long nsettle = long(in.number("nsettle"));
  const long nrelax = 5000;  // in.settle: `unfix visc` then `run 5000`
  const double drag = in.number("viscous");
  const double diameter = 2.0e-3, density = 2000.0;  // in.settle's particletemplate/sphere

  PeerPacking packing;
  packing.boxHigh = Vec3(in.number("Lx"), in.number("Ly"), in.number("Lz"));
  std::mt19937_64 rng(32452867);  // in.settle's insertion seed (another generator, though)
  packing.position = insertNonOverlapping(n, diameter, in.region("ins"), rng);
  std::uniform_real_distribution<double> spread(-0.05, 0.05);  // vel uniform 0 0 -0.1 0.05 ...
  for (std::size_t i = 0; i < n; ++i) {
    packing.id.push_back(i + 1);
    packing.diameter.push_back(diameter);
    packing.density.push_back(density);
    packing.imageX.push_back(0);
    packing.velocity.emplace_back(spread(rng), spread(rng), -0.1 + spread(rng));
    packing.angularVelocity.push_back(Vec3::Zero());
  }

  PeerSlab slab = makePeerSlab(packing, peer);
  dem::DemEngine sys(slab.settings, std::move(slab.particles));
  // fix viscous: F = -gamma v on every particle, applied here as the exact decay of
  // that drag over one step, between steps. It only drains energy while settling.
  for (long s = 0; s < nsettle; ++s) {
    sys.step();
    dem::Particles& p = sys.mutableParticles();
    for (std::size_t i = 0; i < p.size(); ++i) p.velocity[i] *= std::exp(-drag / p.mass[i] * sys.timeStep());
    if ((s + 1) % 5000 == 0)
      progress << "[bench] wetgran settle: step " << s + 1 << " of " << nsettle + nrelax
               << ", kinetic energy " << sys.kineticEnergy() << " J\n";
  }
  sys.run(nrelax);

  const dem::Particles& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    packing.id[i] = p.id[i];
    packing.diameter[i] = 2.0 * p.radius[i];
    packing.position[i] = p.position[i];
    packing.velocity[i] = p.velocity[i];
    packing.angularVelocity[i] = p.angularVelocity[i];
  }
  writeLiggghtsData(packing, dataPath, "wetgran bench: the slab of in.settle settled by wetgran");
  return "settled " + std::to_string(n) + " particles in " + std::to_string(nsettle + nrelax) +
         " steps (final kinetic energy " + std::to_string(sys.kineticEnergy()) + " J)";
}

}  // namespace wetgran::bench
