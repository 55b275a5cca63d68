// fields.h5 / fields.xdmf / cells.csv: round trip, the contract columns, bad paths.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dem/coarse_graining/fieldsFile.hpp"
#include "tests/coarse_graining/shearedRingFields.hpp"

namespace wetgran::dem::cg {
namespace {

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

Fields someFields(const RunConfig& config) { return test::shearedRingFields(config, 2); }

class FieldsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("wetgran-cg-fields-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(FieldsFile, RoundTripKeepsEveryField) {
  RunConfig config = test::smallConfig();
  config.sourceText = "[cell]\ninnerRadius = 0.02\n";
  const Fields f = someFields(config);
  const std::string path = (dir_ / "fields.h5").string();
  writeFields(path, f, config);
  const Fields g = readFields(path);
  ASSERT_EQ(g.grid.size(), f.grid.size());
  EXPECT_EQ(g.grid.radialCount(), f.grid.radialCount());
  EXPECT_EQ(g.samples, f.samples);
  EXPECT_EQ(g.angularVelocity, f.angularVelocity);
  for (std::size_t c = 0; c < f.grid.size(); ++c) {
    EXPECT_EQ(g.r[c], f.r[c]);
    EXPECT_EQ(g.z[c], f.z[c]);
    for (auto m : {&Fields::phi, &Fields::count, &Fields::gammadot, &Fields::tau, &Fields::p, &Fields::eta,
                   &Fields::I, &Fields::mu, &Fields::omega})
      EXPECT_TRUE(same((g.*m)[c], (f.*m)[c])) << c;
    EXPECT_EQ(g.flags[c], f.flags[c]);
    for (int a = 0; a < 3; ++a) {
      EXPECT_TRUE(same(g.velocity[c](a), f.velocity[c](a))) << c;
      for (int b = 0; b < 3; ++b) {
        EXPECT_TRUE(same(g.stress[c](a, b), f.stress[c](a, b))) << c;
        EXPECT_TRUE(same(g.capillaryStress[c](a, b), f.capillaryStress[c](a, b))) << c;
      }
    }
  }
  ASSERT_EQ(g.shearBands.size(), f.shearBands.size());
  for (std::size_t k = 0; k < f.shearBands.size(); ++k) {
    EXPECT_TRUE(same(g.shearBands[k].centre, f.shearBands[k].centre));
    EXPECT_TRUE(same(g.shearBands[k].errorWidth, f.shearBands[k].errorWidth));
    EXPECT_EQ(g.shearBands[k].status, f.shearBands[k].status);
  }
  EXPECT_EQ(readFieldsConfigText(path), config.sourceText);
}

TEST_F(FieldsFile, CompanionsFollowTheContract) {
  const RunConfig config = test::smallConfig();
  const Fields f = someFields(config);
  const std::string path = (dir_ / "fields.h5").string();
  writeFields(path, f, config);
  std::ifstream csv(csvPathFor(path));
  ASSERT_TRUE(csv) << csvPathFor(path);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "r,z,phi,gammadot,tau,p,eta,I,mu,count,flags");
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 10) << line;
    ++rows;
  }
  EXPECT_EQ(rows, f.grid.size());
  std::ifstream bands(shearBandsCsvPathFor(path));
  ASSERT_TRUE(bands);
  std::getline(bands, line);
  EXPECT_EQ(line, "z,Rc,RcError,W,WError,A,AError,B,BError,rmsResidual,points,status");
  rows = 0;
  while (std::getline(bands, line)) ++rows;
  EXPECT_EQ(rows, f.grid.verticalCount());
  std::ifstream xdmf(xdmfPathFor(path));
  ASSERT_TRUE(xdmf);
  std::stringstream text;
  text << xdmf.rdbuf();
  EXPECT_NE(text.str().find("fields.h5:/cells/phi"), std::string::npos);
  EXPECT_NE(text.str().find("fields.h5:/xdmf/quads"), std::string::npos);
  EXPECT_NE(text.str().find("NumberOfElements=\"" + std::to_string(f.grid.size()) + "\""), std::string::npos);
  // No temporary files are left behind.
  for (const auto& entry : std::filesystem::directory_iterator(dir_))
    EXPECT_EQ(entry.path().string().find("partial"), std::string::npos) << entry.path();
}

TEST_F(FieldsFile, BadPathsAreNamed) {
  const RunConfig config = test::smallConfig();
  const Fields f = someFields(config);
  const std::string nowhere = (dir_ / "no-such-folder" / "fields.h5").string();
  try {
    writeFields(nowhere, f, config);
    FAIL() << "writing into a missing folder must fail";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fields.h5"), std::string::npos) << e.what();
  }
  const std::string missing = (dir_ / "missing.h5").string();
  try {
    readFields(missing);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string path = (dir_ / "fields.h5").string();
  writeFields(path, f, config);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 3);
  try {
    readFields(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wetgran::dem::cg
