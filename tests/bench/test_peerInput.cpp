// The peer slab's parameters come from the very LIGGGHTS inputs the benchmark runs
// (bench/peerInput.hpp): the dry and the wet input describe the same system but for the
// liquid, and the wet one's bridge volume is LIGGGHTS' Vbond = 0.05 (V_i + V_j).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "bench/peerInput.hpp"

using namespace wetgran::bench;

namespace {
std::string peerFile(const std::string& name) {
  const char* root = std::getenv("WETGRAN_SOURCE_DIR");
  return std::string(root ? root : ".") + "/bench/peer/" + name;
}
}  // namespace

TEST(PeerInput, TheWetSlabIsTheDrySlabWithLiquid) {
  const PeerParameters dry = readPeerParameters(peerFile("in.bench"));
  const PeerParameters wet = readPeerParameters(peerFile("in.bench_wet"));
  EXPECT_FALSE(dry.wet);
  ASSERT_TRUE(wet.wet);
  EXPECT_EQ(wet.normalStiffness, dry.normalStiffness);
  EXPECT_EQ(wet.tangentialStiffness, dry.tangentialStiffness);
  EXPECT_EQ(wet.normalDamping, dry.normalDamping);
  EXPECT_EQ(wet.tangentialDamping, dry.tangentialDamping);
  EXPECT_EQ(wet.frictionCoefficient, dry.frictionCoefficient);
  EXPECT_EQ(wet.timeStep, dry.timeStep);
  EXPECT_EQ(wet.skin, dry.skin);
  EXPECT_EQ(wet.shearVelocity, dry.shearVelocity);
  EXPECT_EQ(wet.splitY, dry.splitY);
  EXPECT_EQ(wet.bottomLayerTop, dry.bottomLayerTop);
  EXPECT_DOUBLE_EQ(wet.surfaceTension, 0.0206);  // the paper's (DESIGN.md)
  EXPECT_EQ(wet.contactAngle, 0.0);
  // 10 % of a 2 mm grain's volume on each particle: Vbond = 0.05 * 2 * 0.1 * 4.19 ul.
  const double v = peerBridgeVolume(wet, 1e-3);
  EXPECT_NEAR(v, 0.01 * 4.0 / 3.0 * M_PI * 1e-9, 1e-20);
  EXPECT_NEAR(v * 1e12, 42.0, 0.2) << "the paper's V_b = 42 nl";
}
