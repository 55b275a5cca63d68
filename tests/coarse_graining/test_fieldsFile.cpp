// fields.h5 / fields.xdmf / cells.csv: round trip, the contract columns, bad paths.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/hdf5File.hpp"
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
  Fields f = someFields(config);
  for (std::size_t c = 0; c < f.grid.size(); ++c) f.bridgeRuptureRate[c] = 1e3 * double(c);  // not all NaN
  f.bridgeEvents = "counted (test)";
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
                   &Fields::I, &Fields::mu, &Fields::omega, &Fields::coordinationNumber, &Fields::bridgesPerParticle,
                   &Fields::gapBridgeFraction, &Fields::bridgeFormationRate, &Fields::bridgeRuptureRate,
                   &Fields::bridgeFormationsPerStrain, &Fields::bridgeRupturesPerStrain})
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
  ASSERT_EQ(g.bandResolution.size(), f.bandResolution.size());
  for (std::size_t k = 0; k < f.bandResolution.size(); ++k) {
    EXPECT_TRUE(same(g.bandResolution[k].correctedWidth, f.bandResolution[k].correctedWidth));
    EXPECT_TRUE(same(g.bandResolution[k].correctedWidthError, f.bandResolution[k].correctedWidthError));
    EXPECT_TRUE(same(g.bandResolution[k].centreStrainRateRatio, f.bandResolution[k].centreStrainRateRatio));
    EXPECT_EQ(g.bandResolution[k].status, f.bandResolution[k].status);
  }
  EXPECT_EQ(g.warnings, f.warnings);
  EXPECT_EQ(readFieldsConfigText(path), config.sourceText);
  EXPECT_EQ(g.bridgeEvents, f.bridgeEvents);
  // The time-series errors (version 3): NaN here (one sample, no blocks to compare).
  EXPECT_EQ(g.errors.blocks, f.errors.blocks);
  ASSERT_EQ(g.errors.tau.size(), f.grid.size());
  for (std::size_t c = 0; c < f.grid.size(); ++c) {
    EXPECT_TRUE(same(g.errors.omega[c], f.errors.omega[c]));
    EXPECT_TRUE(same(g.errors.tauEffectiveSamples[c], f.errors.tauEffectiveSamples[c]));
  }
}

TEST_F(FieldsFile, ErrorsRoundTripWithUnitsAndDescriptions) {
  const RunConfig config = test::smallConfig();
  Fields f = someFields(config);
  const std::size_t n = f.grid.size();
  f.errors.blocks = 21;
  for (auto m : {&FieldErrors::tau, &FieldErrors::p, &FieldErrors::gammadot, &FieldErrors::mu, &FieldErrors::omega,
                 &FieldErrors::tauEffectiveSamples, &FieldErrors::omegaEffectiveSamples}) {
    (f.errors.*m).resize(n);
    for (std::size_t c = 0; c < n; ++c) (f.errors.*m)[c] = 0.5 + double(c) + 100.0 * double(m == &FieldErrors::p);
  }
  const std::string path = (dir_ / "fields.h5").string();
  writeFields(path, f, config);
  const Fields g = readFields(path);
  EXPECT_EQ(g.errors.blocks, 21u);
  for (std::size_t c = 0; c < n; ++c) {
    EXPECT_EQ(g.errors.p[c], f.errors.p[c]);
    EXPECT_EQ(g.errors.mu[c], f.errors.mu[c]);
    EXPECT_EQ(g.errors.omegaEffectiveSamples[c], f.errors.omegaEffectiveSamples[c]);
  }
  const common::Hdf5File file(path, common::Hdf5File::Mode::read);
  for (const fieldsLayout::DescribedDataset& d : fieldsLayout::cellErrorDatasets) {
    const std::string name = fieldsLayout::in(fieldsLayout::cellsGroup, d.dataset.name);
    EXPECT_EQ(file.textAttribute(name, fieldsLayout::unitsAttribute), d.dataset.units) << name;
    EXPECT_FALSE(file.textAttribute(name, fieldsLayout::descriptionAttribute).empty()) << name;
  }
  EXPECT_EQ(file.integerAttribute(fieldsLayout::metadataGroup, fieldsLayout::metadata::errorBlocks), 21);
}

TEST_F(FieldsFile, AveragingWarningsAreKeptLineByLine) {
  const RunConfig config = test::smallConfig();
  Fields f = someFields(config);
  f.warnings = {"first: the band", "second: phi"};
  const std::string path = (dir_ / "fields.h5").string();
  writeFields(path, f, config);
  EXPECT_EQ(readFields(path).warnings, f.warnings);
  f.warnings.clear();  // none: an empty attribute, read back as no line
  writeFields(path, f, config);
  EXPECT_TRUE(readFields(path).warnings.empty());
}

TEST_F(FieldsFile, FilesWithoutTheBandResolutionGetItFromTheirFits) {
  // Written before issue 10 item 4: no /shearBand/WCorrected...; readFields recomputes
  // them from W, the kernel and the cells in the file.
  const RunConfig config = test::smallConfig();
  const Fields f = someFields(config);
  const std::string path = (dir_ / "fields.h5").string();
  writeFields(path, f, config);
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    for (const char* name : {"WCorrected", "WCorrectedError", "centreStrainRateRatio", "resolution"})
      ASSERT_GE(H5Ldelete(file, (std::string("/shearBand/") + name).c_str(), H5P_DEFAULT), 0) << name;
    H5Fclose(file);
  }
  const Fields g = readFields(path);
  ASSERT_EQ(g.bandResolution.size(), f.bandResolution.size());
  for (std::size_t k = 0; k < f.bandResolution.size(); ++k) {
    EXPECT_TRUE(same(g.bandResolution[k].correctedWidth, f.bandResolution[k].correctedWidth)) << k;
    EXPECT_EQ(g.bandResolution[k].status, f.bandResolution[k].status) << k;
  }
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
  EXPECT_EQ(line,
            "z,Rc,RcError,W,WError,A,AError,B,BError,rmsResidual,points,status,"
            "WCorrected,WCorrectedError,centreStrainRateRatio,resolution");
  rows = 0;
  while (std::getline(bands, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 15) << line;
    ++rows;
  }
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

// ---- fields.h5 describes itself (issue 17 item 8), read with the plain HDF5 C API as
// h5py or ParaView would --------------------------------------------------------------
namespace wetgran::dem::cg {
namespace {

struct H5 {
  explicit H5(const std::string& path) : id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5() {
    if (id >= 0) H5Fclose(id);
  }
  hid_t id;
};

// The class (H5T_INTEGER, H5T_FLOAT, H5T_STRING) of attribute `name` of `object`, or -1.
int attributeClass(hid_t file, const char* object, const char* name) {
  if (H5Aexists_by_name(file, object, name, H5P_DEFAULT) <= 0) return -1;
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  const int c = H5Tget_class(t);
  H5Tclose(t);
  H5Aclose(a);
  return c;
}

std::string textAttribute(hid_t file, const char* object, const char* name) {
  if (attributeClass(file, object, name) != H5T_STRING) return "(none)";
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  std::string text(H5Tget_size(t), '\0');
  H5Aread(a, t, text.data());
  H5Tclose(t);
  H5Aclose(a);
  return text.c_str();
}

// Every dataset's path in the file.
std::vector<std::string> datasets(hid_t file) {
  std::vector<std::string> out;
  H5Ovisit(
      file, H5_INDEX_NAME, H5_ITER_NATIVE,
      [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &out);
  return out;
}

class SelfDescribingFields : public FieldsFile {
 protected:
  void SetUp() override {
    FieldsFile::SetUp();
    RunConfig config = test::smallConfig();
    config.name = "described";
    config.runId = "0123456789abcdef0123456789abcdef";
    fields_ = std::make_unique<Fields>(someFields(config));
    fields_->timeStart = 0.31;
    fields_->timeEnd = 0.35;
    fields_->shearStartTime = 0.3;
    path_ = (dir_ / "fields.h5").string();
    writeFields(path_, *fields_, config);
  }
  std::unique_ptr<Fields> fields_;
  std::string path_;
};

TEST_F(SelfDescribingFields, FormatAttributesAndMetadataLikeTheOtherFiles) {
  const H5 f(path_);
  ASSERT_GE(f.id, 0);
  EXPECT_EQ(textAttribute(f.id, "/", "format"), "wetgran-fields");
  ASSERT_EQ(attributeClass(f.id, "/", "formatVersion"), H5T_INTEGER);
  std::int64_t version = 0;
  const hid_t a = H5Aopen_by_name(f.id, "/", "formatVersion", H5P_DEFAULT, H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_INT64, &version);
  H5Aclose(a);
  EXPECT_EQ(version, 3);
  EXPECT_EQ(textAttribute(f.id, "/metadata", "name"), "described");
  EXPECT_EQ(textAttribute(f.id, "/metadata", "runId"), "0123456789abcdef0123456789abcdef");
  EXPECT_EQ(attributeClass(f.id, "/metadata", "version"), H5T_STRING);
}

TEST_F(SelfDescribingFields, EveryDatasetHasUnits) {
  const H5 f(path_);
  const std::vector<std::string> names = datasets(f.id);
  EXPECT_GE(names.size(), 30u);
  for (const std::string& name : names) {
    EXPECT_EQ(attributeClass(f.id, name.c_str(), "units"), H5T_STRING) << name << " has no units";
  }
  EXPECT_EQ(textAttribute(f.id, "/cells/tau", "units"), "Pa");
  EXPECT_EQ(textAttribute(f.id, "/cells/gammadot", "units"), "1/s");
  EXPECT_EQ(textAttribute(f.id, "/cells/phi", "units"), "1");
}

TEST_F(SelfDescribingFields, ContactFieldsHaveUnitsAndDescriptions) {
  const H5 f(path_);
  EXPECT_EQ(textAttribute(f.id, "/cells/coordinationNumber", "units"), "1");
  EXPECT_EQ(textAttribute(f.id, "/cells/bridgeRuptureRate", "units"), "1/(m^3 s)");
  EXPECT_EQ(textAttribute(f.id, "/cells/bridgeRupturesPerStrain", "units"), "1/m^3");
  for (const char* name : {"coordinationNumber", "bridgesPerParticle", "gapBridgeFraction", "bridgeFormationRate",
                           "bridgeRuptureRate", "bridgeFormationsPerStrain", "bridgeRupturesPerStrain"}) {
    const std::string path = std::string("/cells/") + name;
    EXPECT_GT(textAttribute(f.id, path.c_str(), "description").size(), 20u) << path;
  }
  EXPECT_EQ(textAttribute(f.id, "/metadata", "bridgeEvents"), fields_->bridgeEvents);
}

TEST_F(SelfDescribingFields, CountsAreIntegers) {
  const H5 f(path_);
  EXPECT_EQ(attributeClass(f.id, "/grid", "radialCount"), H5T_INTEGER);
  EXPECT_EQ(attributeClass(f.id, "/grid", "verticalCount"), H5T_INTEGER);
  EXPECT_EQ(attributeClass(f.id, "/metadata", "samples"), H5T_INTEGER);
  // ... and read back as before.
  const Fields g = readFields(path_);
  EXPECT_EQ(g.grid.radialCount(), fields_->grid.radialCount());
  EXPECT_EQ(g.samples, fields_->samples);
}

TEST_F(SelfDescribingFields, TimesAreSimulatedTimeWithTheShearStart) {
  const H5 f(path_);
  EXPECT_EQ(attributeClass(f.id, "/metadata", "shearStartTime"), H5T_FLOAT);
  const Fields g = readFields(path_);
  EXPECT_EQ(g.timeEnd, 0.35);
  EXPECT_EQ(g.shearStartTime, 0.3);
}

TEST_F(SelfDescribingFields, XdmfHasATimeStep) {
  std::ifstream xdmf(xdmfPathFor(path_));
  std::stringstream text;
  text << xdmf.rdbuf();
  // ParaView's Xdmf3 readers see a time step only in a temporal collection.
  EXPECT_NE(text.str().find("GridType=\"Collection\" CollectionType=\"Temporal\""), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("<Time TimeType=\"Single\" Value=\"0.34999999999999998\"/>"), std::string::npos)
      << text.str();
}

TEST_F(FieldsFile, CompanionsAreNamedAfterTheirFieldsFile) {
  const RunConfig config = test::smallConfig();
  writeFields((dir_ / "other.h5").string(), someFields(config), config);
  for (const char* name : {"other.h5", "other.xdmf", "other.cells.csv", "other.shearBands.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / name)) << name;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "cells.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "shearBands.csv"));
}

}  // namespace
}  // namespace wetgran::dem::cg
