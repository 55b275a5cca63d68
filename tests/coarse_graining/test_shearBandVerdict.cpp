// The shear-band verdict (issue 10, item 3): a proper erf band is a band; a packing that
// turns with the outer wall over the static bottom, a band outside the gap and failed
// fits are failed experiments; the in-run check of the particles says the same as the
// verdict of the fields; the verdict survives the fields file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "dem/coarse_graining/bandResolution.hpp"
#include "dem/coarse_graining/fieldsFile.hpp"
#include "dem/coarse_graining/shearBandVerdict.hpp"
#include "dem/coarse_graining/timeAverage.hpp"
#include "dem/experiments/splitBottom/staticBottomRotation.hpp"
#include "tests/coarse_graining/constructedParticles.hpp"

namespace wetgran::dem::cg {
namespace {

namespace code = fieldsLayout::verdict;
using OmegaOf = std::function<double(double r, double z)>;  // omega / Omega

// smallConfig (r_i = 20, r_s = 40, r_o = 60 mm, 4 mm cells, 5 rows), d_P = 1.5 mm and a
// wall layer of 1 mm (no cell centre in it): the static-bottom region is
// 23 mm < r < 37 mm, 1 mm <= z <= 7 mm, which holds the cells at r = 26, 30, 34 mm and
// z = 2, 6 mm.
RunConfig cellConfig() {
  RunConfig c = test::smallConfig();
  c.material.diameter = 1.5e-3;
  c.averaging.wallExclusion = 1e-3;
  return c;
}

// Free particles on a 1 mm lattice of the quarter ring, each turning at omega(r, z) Omega.
Snapshot lattice(const RunConfig& config, const OmegaOf& ratio) {
  const double Omega = 2.0 * test::pi * config.cell.rotationFrequency;
  Snapshot s;
  for (double z = 0.5e-3; z < config.cell.fillHeight; z += 1e-3)
    for (double r = config.cell.innerRadius + 0.5e-3; r < config.cell.outerRadius; r += 1e-3)
      for (double phi = 0.05; phi < 1.5; phi += 0.1) {
        const Vec3 x = test::cylindricalPoint(r, phi, z);
        test::addParticle(s, x, ratio(r, z) * Omega * Vec3(-x.y(), x.x(), 0.0));
      }
  return s;
}

Fields averaged(const RunConfig& config, const Snapshot& s) {
  TimeAverage average(config);
  average.add(s);
  return average.evaluate();
}

// The split-bottom band (Eq. 21): R_c(z) = r_s at the bottom, moving inwards with height.
double properBand(double r, double z) { return 0.5 + 0.5 * std::erf((r - (0.040 - 0.3 * z)) / 0.004); }

TEST(ShearBandVerdict, ProperErfBandIsABand) {
  const RunConfig config = cellConfig();
  const Snapshot s = lattice(config, properBand);
  const Fields f = averaged(config, s);
  EXPECT_EQ(f.verdict.code, code::band) << f.verdict.sentence;
  EXPECT_FALSE(f.verdict.failed());
  EXPECT_EQ(f.verdict.failedRows, 0u) << f.verdict.sentence;
  EXPECT_EQ(f.verdict.fittedRows, 4u);  // the fifth row (z 16-20 mm) lies above the fill
  EXPECT_LT(f.verdict.staticBottomOmegaRatio, 0.05);
  EXPECT_EQ(f.verdict.sentence.rfind("band: R_c = ", 0), 0u) << f.verdict.sentence;
  EXPECT_NEAR(f.shearBands.at(0).centre, 0.040 - 0.3 * 0.002, 0.5e-3);
  // The in-run check of the same particles agrees.
  const StaticBottomRotation now = staticBottomRotation(s, staticBottomRegion(config), f.angularVelocity);
  EXPECT_GT(now.particles, 0u);
  EXPECT_FALSE(now.turnsWithWall());
  EXPECT_NEAR(now.omegaRatio, f.verdict.staticBottomOmegaRatio, 0.02);
}

TEST(ShearBandVerdict, RigidRotationOverTheStaticBottomTurnsWithTheOuterWall) {
  const RunConfig config = cellConfig();
  // Everything turns with the outer wall, or (issue 10) the band sits at 23 mm, near the inner wall.
  for (const OmegaOf& ratio : {OmegaOf([](double, double) { return 1.0; }),
                               OmegaOf([](double r, double) { return 0.5 + 0.5 * std::erf((r - 0.023) / 0.003); })}) {
    const Snapshot s = lattice(config, ratio);
    const Fields f = averaged(config, s);
    EXPECT_EQ(f.verdict.code, code::turnsWithOuterWall) << f.verdict.sentence;
    EXPECT_TRUE(f.verdict.failed());
    EXPECT_GT(f.verdict.staticBottomOmegaRatio, 0.8);
    EXPECT_NE(f.verdict.sentence.find("no band: the material over the static bottom turns with the outer wall "
                                      "(omega/Omega = "),
              std::string::npos)
        << f.verdict.sentence;
    EXPECT_NE(f.verdict.sentence.find("23 mm < r < 37 mm, 1 mm <= z <= 7 mm"), std::string::npos)
        << f.verdict.sentence;
    EXPECT_NE(verdictLine(f.verdict).find("WARNING: failed experiment"), std::string::npos);
    const StaticBottomRotation now = staticBottomRotation(s, staticBottomRegion(config), f.angularVelocity);
    EXPECT_TRUE(now.turnsWithWall());
    // The particles' region reaches 1 mm nearer the band than the cells' (24-36 mm).
    EXPECT_NEAR(now.omegaRatio, f.verdict.staticBottomOmegaRatio, 0.03);
  }
}

// The band of issue 10's quick wet run: it starts 4 d_P inside the split (the bottom does not
// hold the material near it), though the material further in is at rest.
TEST(ShearBandVerdict, BandThatDoesNotStartAtTheSplitIsOffSplit) {
  const RunConfig config = cellConfig();
  const Fields f = averaged(config, lattice(config, [](double r, double z) {
    return 0.5 + 0.5 * std::erf((r - (0.034 - 0.3 * z)) / 0.004);
  }));
  EXPECT_LT(f.verdict.staticBottomOmegaRatio, staticBottomRotationThreshold);
  EXPECT_EQ(f.verdict.code, code::offSplit) << f.verdict.sentence;
  EXPECT_TRUE(f.verdict.failed());
  EXPECT_EQ(f.verdict.sentence.rfind("the band does not start at the split: R_c = 33.", 0), 0u) << f.verdict.sentence;
  EXPECT_NE(f.verdict.sentence.find("d_P) inside r_s = 40 mm (a band starts within 2 d_P of it): the material over "
                                    "the static bottom near the split turns with the outer wall"),
            std::string::npos)
      << f.verdict.sentence;
}

// Fields of the cell with no material over the static bottom and the given band rows.
Fields withRows(const RunConfig& config, const std::vector<ShearBandFit>& rows) {
  Fields f(CylindricalGrid::fromConfig(config));
  f.angularVelocity = 2.0 * test::pi * config.cell.rotationFrequency;
  f.shearBands = rows;
  return f;
}

ShearBandFit row(double z, ShearBandStatus status, double centre, double width = 0.004) {
  ShearBandFit fit;
  fit.z = z;
  fit.points = 10;
  fit.status = status;
  fit.centre = centre;
  fit.width = width;
  fit.A = fit.B = 0.5;  // a band's profile (paper: A ~ B ~ 0.5); a flat one is no band
  return fit;
}

TEST(ShearBandVerdict, BandOutsideTheGapLeavesIt) {
  const RunConfig config = cellConfig();
  using S = ShearBandStatus;
  const ShearBandVerdict v = judgeShearBand(
      withRows(config, {row(0.002, S::converged, 0.040), row(0.006, S::outsideGap, 0.065),
                        row(0.010, S::outsideGap, 0.090), row(0.014, S::outsideGap, 0.120),
                        row(0.018, S::tooFewPoints, NAN)}),
      config);
  EXPECT_EQ(v.code, code::leavesGap) << v.sentence;
  EXPECT_TRUE(v.failed());
  EXPECT_EQ(v.fittedRows, 4u);
  EXPECT_EQ(v.outsideRows, 3u);
  EXPECT_TRUE(std::isnan(v.staticBottomOmegaRatio));
  EXPECT_EQ(v.sentence, "the band leaves the gap (20 mm, 60 mm) at z = 6 mm: R_c outside it in 3 of 4 rows");
}

TEST(ShearBandVerdict, MostRowsFailedIsAFailureHalfIsNot) {
  const RunConfig config = cellConfig();
  using S = ShearBandStatus;
  // Not converged, outside, wider than the 40 mm gap: 3 of 5 rows failed.
  const ShearBandVerdict failed = judgeShearBand(
      withRows(config, {row(0.002, S::converged, 0.040), row(0.006, S::converged, 0.038),
                        row(0.010, S::notConverged, NAN), row(0.014, S::outsideGap, -0.01),
                        row(0.018, S::converged, 0.030, 0.085)}),
      config);
  EXPECT_EQ(failed.code, code::fitsFailed) << failed.sentence;
  EXPECT_EQ(failed.sentence, "band fits failed in 3 of 5 rows (1 not converged, 1 with R_c outside (20 mm, 60 mm), "
                             "1 wider than the gap)");
  // 2 of 4 failed: a band, and its sentence says what failed.
  const ShearBandVerdict half = judgeShearBand(
      withRows(config, {row(0.002, S::converged, 0.040), row(0.006, S::converged, 0.038),
                        row(0.010, S::notConverged, NAN), row(0.014, S::outsideGap, -0.01)}),
      config);
  EXPECT_EQ(half.code, code::band) << half.sentence;
  EXPECT_EQ(half.sentence, "band: R_c = 40 mm at z = 2 mm to 38 mm at z = 6 mm; fits failed in 2 of 4 rows; the "
                           "static bottom not measured (no usable cell over it)");
}

// A converged fit of a flat profile (|B| < 0.05) is no band: the verdict counts it as a
// failed row, as the band's resolution code calls it noBandFitted.
TEST(ShearBandVerdict, FlatRowsAreNoBandForTheVerdictAndTheResolution) {
  const RunConfig config = cellConfig();
  using S = ShearBandStatus;
  std::vector<ShearBandFit> rows{row(0.002, S::converged, 0.040), row(0.006, S::converged, 0.030),
                                 row(0.010, S::converged, 0.050)};
  rows[1].B = rows[2].B = 1e-14;
  const ShearBandVerdict v = judgeShearBand(withRows(config, rows), config);
  EXPECT_EQ(v.code, code::fitsFailed) << v.sentence;
  EXPECT_EQ(v.sentence, "band fits failed in 2 of 3 rows (0 not converged, 0 with R_c outside (20 mm, 60 mm), "
                        "0 wider than the gap, 2 flat, |B| < 0.05)");
  for (const ShearBandFit& r : rows) {
    EXPECT_EQ(showsBand(r), r.B == 0.5);
    EXPECT_EQ(bandResolution(r, 0.0, 0.002).status == noBandFitted, !showsBand(r));
  }
}

TEST(ShearBandVerdict, NoRotationOrNoMaterialIsNotAssessed) {
  RunConfig config = cellConfig();
  Fields still = withRows(config, {row(0.002, ShearBandStatus::converged, 0.040)});
  still.angularVelocity = 0.0;
  EXPECT_EQ(judgeShearBand(still, config).code, code::notAssessed);
  EXPECT_FALSE(judgeShearBand(still, config).failed());
  const ShearBandVerdict empty = judgeShearBand(withRows(config, {row(0.002, ShearBandStatus::tooFewPoints, NAN)}), config);
  EXPECT_EQ(empty.code, code::notAssessed) << empty.sentence;
}

TEST(StaticBottomRotation, CountsOnlyFreeParticlesOverTheStaticBottom) {
  const RunConfig config = cellConfig();
  const StaticBottomRegion region = staticBottomRegion(config);
  EXPECT_DOUBLE_EQ(region.rMin, 0.023);
  EXPECT_DOUBLE_EQ(region.rMax, 0.037);
  EXPECT_DOUBLE_EQ(region.zMin, 0.001);
  EXPECT_DOUBLE_EQ(region.zMax, 0.007);
  const double Omega = 0.5;
  Snapshot s;
  const auto add = [&](double r, double z, double ratio, Mobility m, double mass) {
    const Vec3 x = test::cylindricalPoint(r, 0.7, z);
    test::addParticle(s, x, ratio * Omega * Vec3(-x.y(), x.x(), 0.0), 0.5e-3, mass, m);
  };
  add(0.030, 0.002, 0.0, Mobility::free, 3e-6);          // at rest in the region
  add(0.025, 0.003, 1.0, Mobility::free, 1e-6);          // turning with the wall in the region
  add(0.030, 0.004, 1.0, Mobility::rotatingWall, 1e-6);  // a wall particle: not material
  add(0.045, 0.002, 1.0, Mobility::free, 1e-6);          // over the rotating bottom
  add(0.030, 0.010, 1.0, Mobility::free, 1e-6);          // above the region
  const StaticBottomRotation mixed = staticBottomRotation(s, region, Omega);
  EXPECT_EQ(mixed.particles, 2u);
  EXPECT_DOUBLE_EQ(mixed.omegaRatio, 0.25);  // mass-weighted: (3 * 0 + 1 * 1) / 4
  EXPECT_FALSE(mixed.turnsWithWall());
  s.mass[0] = 0.5e-6;
  EXPECT_TRUE(staticBottomRotation(s, region, Omega).turnsWithWall());  // 1 / 1.5
  EXPECT_EQ(staticBottomRotation(s, region, 0.0).particles, 0u);        // no shear, no check
}

TEST(ShearBandVerdict, IsWrittenToAndReadFromTheFieldsFile) {
  const RunConfig config = cellConfig();
  const Fields f = averaged(config, lattice(config, [](double, double) { return 1.0; }));
  const auto file = std::filesystem::temp_directory_path() / ("verdict_" + std::to_string(::getpid()) + ".h5");
  writeFields(file.string(), f, config);
  const Fields back = readFields(file.string());
  EXPECT_EQ(back.verdict.code, code::turnsWithOuterWall);
  EXPECT_EQ(back.verdict.sentence, f.verdict.sentence);
  EXPECT_DOUBLE_EQ(back.verdict.staticBottomOmegaRatio, f.verdict.staticBottomOmegaRatio);
  for (const std::string& p : fieldsFilesFor(file.string())) std::filesystem::remove(p);
}

}  // namespace
}  // namespace wetgran::dem::cg
