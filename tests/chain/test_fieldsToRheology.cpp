// Coarse graining -> rheology: wetgran-fit must read the fields.h5 and cells.csv that
// wetgran-dem writes (docs/file-formats.md, "Coarse-grained fields") with every value
// and flag intact, and the grain's diameter and density from fields.h5's metadata,
// which I (Eq. 20) and the flow rule's muICoeffs depend on. A change to the layout on
// either side fails here, not in a user's fit.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "common/fieldsLayout.hpp"
#include "common/hdf5File.hpp"
#include "dem/coarse_graining/fieldsFile.hpp"
#include "rheology/fits/frictionLaw.hpp"
#include "rheology/fits/pointSelection.hpp"
#include "rheology/readers/cellTable.hpp"
#include "tests/coarse_graining/shearedRingFields.hpp"

namespace wetgran {
namespace {

namespace cg = dem::cg;

// Both stages take the flag bits from the one declaration (common/fieldsLayout.hpp);
// they must still be the bits docs/file-formats.md documents.
static_assert(std::uint32_t(cg::tooFewParticles) == 1u && std::uint32_t(rheology::tooFewParticles) == 1u);
static_assert(std::uint32_t(cg::lowStrainRate) == 2u && std::uint32_t(rheology::lowStrainRate) == 2u);
static_assert(std::uint32_t(cg::wallLayer) == 4u && std::uint32_t(rheology::wallLayer) == 4u);
static_assert(std::uint32_t(cg::notFinite) == 8u && std::uint32_t(rheology::notFinite) == 8u);

// Both NaN (an empty cell's eta, I) or equal to `relative`.
bool agrees(double written, double read, double relative) {
  if (std::isnan(written) || std::isnan(read)) return std::isnan(written) && std::isnan(read);
  return std::abs(written - read) <= relative * std::abs(written);
}

class FieldsToRheology : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("wetgran-contract-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    config_ = cg::test::smallConfig();
    fields_ = std::make_unique<cg::Fields>(cg::test::shearedRingFields(config_, 7));
    h5_ = (dir_ / "fields.h5").string();
    cg::writeFields(h5_, *fields_, config_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Every column of `t` against the fields, to `relative` (0 = bit for bit).
  void expectSameCells(const rheology::CellTable& t, double relative) const {
    const cg::Fields& f = *fields_;
    ASSERT_EQ(t.size(), f.grid.size());
    std::size_t flagged = 0;
    for (std::size_t c = 0; c < f.grid.size(); ++c) {
      EXPECT_TRUE(agrees(f.r[c], t.r[c], relative)) << "r, cell " << c;
      EXPECT_TRUE(agrees(f.z[c], t.z[c], relative)) << "z, cell " << c;
      EXPECT_TRUE(agrees(f.phi[c], t.phi[c], relative)) << "phi, cell " << c;
      EXPECT_TRUE(agrees(f.gammadot[c], t.gammadot[c], relative)) << "gammadot, cell " << c;
      EXPECT_TRUE(agrees(f.tau[c], t.tau[c], relative)) << "tau, cell " << c;
      EXPECT_TRUE(agrees(f.p[c], t.p[c], relative)) << "p, cell " << c;
      EXPECT_TRUE(agrees(f.eta[c], t.eta[c], relative)) << "eta, cell " << c;
      EXPECT_TRUE(agrees(f.I[c], t.I[c], relative)) << "I, cell " << c;
      EXPECT_TRUE(agrees(f.mu[c], t.mu[c], relative)) << "mu, cell " << c;
      EXPECT_TRUE(agrees(f.count[c], t.count[c], relative)) << "count, cell " << c;
      EXPECT_EQ(f.flags[c], t.flags[c]) << "flags, cell " << c;
      flagged += f.flags[c] != 0;
    }
    // The check means something only if both kinds of cell are there.
    EXPECT_GT(flagged, 0u);
    EXPECT_LT(flagged, f.grid.size());
  }

  std::filesystem::path dir_;
  dem::RunConfig config_;
  std::unique_ptr<cg::Fields> fields_;
  std::string h5_;
};

TEST_F(FieldsToRheology, Hdf5CellsAreReadBitForBit) {
  const rheology::CellTable t = rheology::readCellTable(h5_);
  expectSameCells(t, 0.0);
}

TEST_F(FieldsToRheology, Hdf5MetadataGivesTheGrain) {
  const rheology::CellTable t = rheology::readCellTable(h5_);
  ASSERT_GT(fields_->particleDiameter, 0.0);
  EXPECT_EQ(t.particleDiameter(), fields_->particleDiameter);
  EXPECT_EQ(t.particleDensity(), fields_->particleDensity);
}

TEST_F(FieldsToRheology, AveragingWarningsTravelWithTheFile) {
  cg::Fields f = *fields_;
  f.warnings = {"the averaging does not resolve the shear band at z = 2 mm", "phi exceeds 0.74"};
  const std::string h5 = (dir_ / "warned.h5").string();
  cg::writeFields(h5, f, config_);
  EXPECT_EQ(rheology::readCellTable(h5).runs.at(0).averagingWarnings, f.warnings);
}

TEST_F(FieldsToRheology, CsvCellsAgreeToTheirPrintedDigits) {
  const std::string csv = cg::csvPathFor(h5_);
  ASSERT_TRUE(std::filesystem::exists(csv)) << "writeFields wrote no " << csv;
  const rheology::CellTable t = rheology::readCellTable(csv);
  expectSameCells(t, 1e-8);  // cells.csv prints 10 significant digits
}

// A fields file as version 1 wrote it (before issue 17): no root format attributes,
// the contract's /cells columns and /metadata with float64 counts. wetgran-fit must
// still read it, and read it as it reads the current (version 2) file.
// formatVersion 2: the same with the root format attributes, as version 2 wrote before
// the time-series errors.
void writeVersion1(const std::string& path, const cg::Fields& f, std::int64_t formatVersion = 0) {
  namespace layout = fieldsLayout;
  common::Hdf5File file(path, common::Hdf5File::Mode::create);
  if (formatVersion > 0) {
    file.setFixedTextAttribute("/", layout::formatAttribute, layout::format);
    file.setAttribute("/", layout::formatVersionAttribute, formatVersion);
  }
  file.createGroup(layout::cellsGroup);
  const std::vector<double>* columns[] = {&f.r, &f.z, &f.phi, &f.gammadot, &f.tau, &f.p, &f.eta, &f.I, &f.mu, &f.count};
  for (std::size_t k = 0; k < 10; ++k) file.write(layout::in(layout::cellsGroup, layout::tableColumns[k]), *columns[k]);
  file.write(layout::in(layout::cellsGroup, layout::cell::flags), f.flags);
  file.createGroup(layout::metadataGroup);
  file.setFixedTextAttribute(layout::metadataGroup, layout::metadata::version, "0.9.0");
  file.setAttribute(layout::metadataGroup, layout::metadata::samples, static_cast<double>(f.samples));
  file.setAttribute(layout::metadataGroup, layout::metadata::particleDiameter, f.particleDiameter);
  file.setAttribute(layout::metadataGroup, layout::metadata::particleDensity, f.particleDensity);
  file.close();
}

TEST_F(FieldsToRheology, Version1FilesAreStillRead) {
  const std::string old = (dir_ / "fields_v1.h5").string();
  writeVersion1(old, *fields_);
  const rheology::CellTable t = rheology::readCellTable(old);
  expectSameCells(t, 0.0);
  EXPECT_EQ(t.particleDiameter(), fields_->particleDiameter);
  EXPECT_EQ(t.runs[0].version, "0.9.0");
}

TEST_F(FieldsToRheology, FilesNameTheirFormat) {
  common::Hdf5File file(h5_, common::Hdf5File::Mode::read);
  EXPECT_EQ(file.textAttribute("/", fieldsLayout::formatAttribute), "wetgran-fields");
  EXPECT_EQ(file.integerAttribute("/", fieldsLayout::formatVersionAttribute), 3);
}

// Version 2 (before the time-series errors): read, no errors, and the friction fit of its
// cells falls back to unweighted and says so.
TEST_F(FieldsToRheology, Version2FilesWithoutErrorsAreReadAndFitUnweighted) {
  const std::string old = (dir_ / "fields_v2.h5").string();
  writeVersion1(old, *fields_, 2);
  const rheology::CellTable t = rheology::readCellTable(old);
  expectSameCells(t, 0.0);
  EXPECT_FALSE(t.hasErrors());
  rheology::SelectionReport report;
  const rheology::FlowPoints pts = rheology::selectCells(t, rheology::CellSelection{}, report);
  ASSERT_GT(pts.size(), 3u);
  const rheology::FitResult f = rheology::fitFrictionLaw(
      pts.p, pts.tau, rheology::FrictionFitOptions{std::nullopt, pts.tauError, pts.pError, pts.effectiveSamples});
  EXPECT_FALSE(f.weighting.weighted);
  EXPECT_NE(f.weighting.note.find("no time-series errors"), std::string::npos) << f.weighting.note;
}

// Version 3: the errors coarse graining writes reach the fit unchanged and weight it.
TEST_F(FieldsToRheology, ErrorsOfVersion3FilesWeightTheFrictionFit) {
  cg::Fields f = *fields_;
  const std::size_t n = f.grid.size();
  f.errors.blocks = 21;
  f.errors.tau.assign(n, 0.0);
  f.errors.p.assign(n, 0.0);
  f.errors.tauEffectiveSamples.assign(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    f.errors.tau[c] = 0.01 * std::abs(f.tau[c]) + 1e-3 * double(c + 1);
    f.errors.p[c] = 0.02 * std::abs(f.p[c]);
    f.errors.tauEffectiveSamples[c] = 5.0 + double(c % 7);
  }
  const std::string path = (dir_ / "withErrors.h5").string();
  cg::writeFields(path, f, config_);
  const rheology::CellTable t = rheology::readCellTable(path);
  ASSERT_TRUE(t.hasErrors());
  for (std::size_t c = 0; c < n; ++c) {
    EXPECT_EQ(t.tauError[c], f.errors.tau[c]);
    EXPECT_EQ(t.pError[c], f.errors.p[c]);
    EXPECT_EQ(t.tauEffectiveSamples[c], f.errors.tauEffectiveSamples[c]);
  }
  rheology::SelectionReport report;
  const rheology::FlowPoints pts = rheology::selectCells(t, rheology::CellSelection{}, report);
  ASSERT_EQ(pts.tauError.size(), pts.size());
  const rheology::FitResult fit = rheology::fitFrictionLaw(
      pts.p, pts.tau, rheology::FrictionFitOptions{std::nullopt, pts.tauError, pts.pError, pts.effectiveSamples});
  EXPECT_TRUE(fit.weighting.weighted) << fit.weighting.note;
  EXPECT_EQ(fit.weighting.effectiveSampleCells, pts.size());
}

TEST_F(FieldsToRheology, AnotherFormatIsRefusedByName) {
  const std::string other = (dir_ / "snapshot_like.h5").string();
  {
    common::Hdf5File file(other, common::Hdf5File::Mode::create);
    file.setAttribute("/", "format", std::string("wetgran-dem-snapshot"));
    file.setAttribute("/", "formatVersion", std::int64_t{2});
    file.close();
  }
  try {
    rheology::readCellTable(other);
    FAIL() << "read a snapshot as a fields file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(other + ": not a fields file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wetgran
