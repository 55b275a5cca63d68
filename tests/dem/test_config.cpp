// The TOML reader (dem/config): defaults, units, base files, the resolved text, and
// every kind of invalid input rejected with file, line, key and allowed range.
#include <gtest/gtest.h>

#include "tests/dem/test_io_folder.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <vector>

#include "dem/config/configKeys.hpp"
#include "dem/config/configReader.hpp"
#include "dem/config/configWriter.hpp"

namespace fs = std::filesystem;
using namespace wetgran::dem;
using wetgran::dem::testing::freshFolder;

namespace {

// Expects `text` (read as a file called `label`) to be rejected with a message that
// contains every one of `parts`.
void expectRejected(const std::string& text, std::initializer_list<const char*> parts,
                    const std::string& label = "bad.toml") {
  try {
    configFromText(text, label);
    FAIL() << "accepted:\n" << text;
  } catch (const ConfigError& error) {
    const std::string message = error.what();
    for (const char* part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
}


void writeFile(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(ConfigReader, MinimalFileGivesThePapersDefaults) {
  const RunConfig c = configFromText("name = \"defaults\"\n", "min.toml");
  const RunConfig paper;
  EXPECT_EQ(c.name, "defaults");
  EXPECT_EQ(c.material.contact.normal.stiffness, paper.material.contact.normal.stiffness);
  EXPECT_EQ(c.material.contact.tangential.friction, 0.01);
  EXPECT_EQ(c.material.density, 2000.0);
  EXPECT_EQ(c.cell.outerRadius, paper.cell.outerRadius);
  EXPECT_EQ(c.material.capillary.law, CapillaryLaw::none);
  EXPECT_EQ(c.protocol.shearDuration, 20.0);
}

TEST(ConfigReader, UnitsAreConvertedToSI) {
  const RunConfig c = configFromText(R"(name = "units"
[material]
diameter_mm = 2
[material.capillary]
law = "willett_simple"
bridge_volume_nl = 42
contact_angle_deg = 10
[cell]
outer_radius_mm = 110.0
[protocol]
neighbour_skin_mm = 0.2
)", "units.toml");
  EXPECT_DOUBLE_EQ(c.material.diameter, 2e-3);
  EXPECT_DOUBLE_EQ(c.material.capillary.bridgeVolume, 42e-12);
  EXPECT_EQ(c.material.capillary.contactAngle, 10.0 * M_PI / 180.0);  // radians, converted where read
  EXPECT_EQ(c.material.capillary.law, CapillaryLaw::willettSimple);
  EXPECT_DOUBLE_EQ(c.cell.outerRadius, 0.110);
  EXPECT_DOUBLE_EQ(c.protocol.neighbourSkin, 0.2e-3);
}

TEST(ConfigReader, ResolvedTextReadsBackBitIdentically) {
  RunConfig c = configFromText(R"(name = "odd \"name\""
threads = 3
[material]
diameter_mm = 1.2345678901234567
[material.capillary]
law = "willett_full"
bridge_volume_nl = 4.2
contact_angle_deg = 20
[cell]
sector_angle_deg = 30
[protocol]
seed = 9000000000000000000
)", "odd.toml");
  c = withResolvedText(c);
  const RunConfig again = configFromText(c.sourceText, "again.toml");
  for (const config::KeySpec& key : config::configKeys()) {
    EXPECT_EQ(key.get(again), key.get(c)) << key.path;
  }
  EXPECT_EQ(again.material.diameter, c.material.diameter);
  EXPECT_EQ(again.material.capillary.bridgeVolume, c.material.capillary.bridgeVolume);
  EXPECT_EQ(again.protocol.seed, 9000000000000000000ull);
  EXPECT_EQ(again.name, "odd \"name\"");
  RunConfig relabelled = again;
  relabelled.sourceFile = c.sourceFile;  // the header names the file it came from
  EXPECT_EQ(resolvedConfigText(relabelled), c.sourceText);
}

TEST(ConfigReader, ConvertedValuesReadBackFromTheResolvedText) {
  // Parsed once: a run uses the values as first converted, and resume reads the
  // resolved text; the two agree bit for bit for values in mm and nl (decimal ones
  // as users write them and arbitrary doubles).
  std::vector<double> values;
  for (int m = 1; m <= 20000; ++m) values.push_back(m * 0.0137);
  for (int m = 1; m <= 2000; ++m) values.push_back(1.0 / m + m * 1e-7);
  for (double x : values) {
    RunConfig c;
    c.averaging.kernelWidth = x * 1e-3;
    c.material.capillary.bridgeVolume = x * 1e-12;
    const std::string text = "name = \"x\"\n[material.capillary]\nbridge_volume_nl = " +
                             config::formatValue(config::KeySpec{}, c.material.capillary.bridgeVolume / 1e-12) +
                             "\n[averaging]\nkernel_width_mm = " +
                             config::formatValue(config::KeySpec{}, c.averaging.kernelWidth / 1e-3) + "\n";
    const RunConfig again = configFromText(text, "readback.toml");
    ASSERT_EQ(again.averaging.kernelWidth, c.averaging.kernelWidth) << x;
    ASSERT_EQ(again.material.capillary.bridgeVolume, c.material.capillary.bridgeVolume) << x;
  }
}

TEST(ConfigReader, BridgeDuringOverlapIsAChoiceWithThePapersDefault) {
  const std::string wet = "name = \"w\"\n[material.capillary]\nlaw = \"willett_simple\"\n"
                          "bridge_volume_nl = 42\ncontact_angle_deg = 0\n";
  EXPECT_TRUE(configFromText(wet, "w.toml").material.capillary.duringOverlap);  // paper 3.3
  const RunConfig off = configFromText(wet + "bridge_during_overlap = false\n", "w.toml");
  EXPECT_FALSE(off.material.capillary.duringOverlap);
  EXPECT_NE(off.sourceText.find("bridge_during_overlap = false"), std::string::npos);
  EXPECT_FALSE(configFromText(off.sourceText, "copy.toml").material.capillary.duringOverlap);
  expectRejected(wet + "bridge_during_overlap = \"no\"\n",
                 {"bad.toml:6:", "material.capillary.bridge_during_overlap", "true or false"});
  expectRejected(wet + "bridge_during_overlap = 0\n",
                 {"bad.toml:6:", "material.capillary.bridge_during_overlap", "true or false"});
}

TEST(ConfigReader, SectorAngleIsConvertedOnceToRadians) {
  const RunConfig c = configFromText("name = \"s\"\n[cell]\nsector_angle_deg = 30\n", "s.toml");
  EXPECT_EQ(c.cell.sectorAngle.degrees(), 30.0);
  EXPECT_EQ(c.cell.sectorAngle.radians(), 30.0 * M_PI / 180.0);
  EXPECT_EQ(RunConfig{}.cell.sectorAngle.radians(), 2.0 * M_PI);  // the full ring
}

TEST(ConfigReader, WrongTypeNamesFileLineKeyAndRange) {
  expectRejected("name = \"x\"\n[material]\ndensity = \"heavy\"\n",
                 {"bad.toml:3:", "material.density", "wrong type", "a number", "(0, 100000] kg/m^3"});
  expectRejected("name = \"x\"\n[protocol]\nseed = 1.5\n",
                 {"bad.toml:3:", "protocol.seed", "an integer", "[0, 9.2e+18]"});
  expectRejected("name = \"x\"\n\n[averaging]\nonline = 1\n",
                 {"bad.toml:4:", "averaging.online", "true or false"});
  expectRejected("name = 7\n", {"bad.toml:1:", "name", "a text"});
  expectRejected("name = \"x\"\nmaterial = 3\n", {"bad.toml:2:", "material", "expected a table"});
}

TEST(ConfigReader, MissingRequiredKeyIsNamed) {
  expectRejected("[material]\ndensity = 2000\n", {"bad.toml:1:", "required key 'name'"});
  // A wet material must state its liquid.
  expectRejected("name = \"wet\"\n[material.capillary]\nlaw = \"willett_simple\"\ncontact_angle_deg = 0\n",
                 {"bad.toml:3:", "material.capillary.bridge_volume_nl", "required", "(0, 1e+06] nl"});
}

TEST(ConfigReader, OutOfRangeNamesFileLineKeyAndRange) {
  expectRejected("name = \"x\"\n[material.contact]\nfriction_coefficient = -0.1\n",
                 {"bad.toml:3: material.contact.friction_coefficient = -0.1 is out of range [0, 10]"});
  expectRejected("name = \"x\"\n[material.capillary]\ncontact_angle_deg = 90\n",
                 {"bad.toml:3:", "contact_angle_deg = 90", "[0, 90) degree"});
  expectRejected("name = \"x\"\n[cell]\nsector_angle_deg = 0\n", {"bad.toml:3:", "(0, 360]"});
  expectRejected("name = \"x\"\n[cell]\nsector_angle_deg = nan\n", {"bad.toml:3:", "nan"});
  expectRejected("name = \"x\"\nthreads = -1\n", {"bad.toml:2:", "threads = -1", "[0, 1024]"});
  expectRejected("name = \"x\"\n[protocol]\nfill = \"poured\"\n",
                 {"bad.toml:3:", "protocol.fill", "one of \"lattice\", \"random_insertion\""});
}

TEST(ConfigReader, InconsistentValuesNameBothKeys) {
  expectRejected("name = \"x\"\n[cell]\nsplit_radius_mm = 120\nouter_radius_mm = 110\n",
                 {"bad.toml:3:", "cell.split_radius_mm = 120 (bad.toml:3)",
                  "cell.outer_radius_mm = 110 (bad.toml:4)"});
  expectRejected("name = \"x\"\n[averaging]\nstart_s = 5\nend_s = 4\n",
                 {"bad.toml:4:", "averaging.start_s = 5", "averaging.end_s = 4"});
  expectRejected("name = \"x\"\n[protocol]\nshear_duration_s = 2\n",
                 {"output.snapshot_start_s = 15 (default)", "protocol.shear_duration_s = 2 (bad.toml:3)"});
  expectRejected("name = \"x\"\n[material]\npolydispersity = 0.1\n",
                 {"bad.toml:3:", "material.polydispersity", "monodisperse"});
}

TEST(ConfigRules, TheCellTheEngineWouldRefuseIsRefusedOnReading) {
  // The rules that the experiment and the engine apply, now applied by `check` too.
  expectRejected("name = \"x\"\n[cell]\nsector_angle_deg = 200\n",
                 {"bad.toml:3:", "cell.sector_angle_deg = 200 (bad.toml:3)", "at most 180", "360"});
  expectRejected("name = \"x\"\n[cell]\nsector_angle_deg = 1\n",
                 {"bad.toml:3:", "cell.sector_angle_deg = 1", "too narrow", "cell.inner_radius_mm = 14.7 (default)",
                  "protocol.neighbour_skin_mm = 0.2 (default)"});
  expectRejected("name = \"x\"\n[cell]\nfill_height_mm = 3\n",
                 {"bad.toml:3:", "cell.fill_height_mm = 3", "two particle diameters", "material.diameter_mm = 2"});
  expectRejected("name = \"x\"\n[cell]\ninner_radius_mm = 14\nsplit_radius_mm = 15\nouter_radius_mm = 18\n",
                 {"bad.toml:5:", "gap between", "too narrow for the particles", "must exceed 4.1 mm"});
  expectRejected("name = \"x\"\n[averaging]\nradial_cell_size_mm = 100\n",
                 {"bad.toml:3:", "averaging.radial_cell_size_mm = 100", "at most the gap r_o - r_i = 95.3 mm"});
  expectRejected("name = \"x\"\n[averaging]\nvertical_cell_size_mm = 60\n",
                 {"bad.toml:3:", "averaging.vertical_cell_size_mm = 60", "grid height 50 mm",
                  "cell.fill_height_mm = 40 (default)"});
}

TEST(ConfigRules, TimeStepAndIntervalsAgainstTheContactDuration) {
  // t_c = 6.14e-4 s for the paper's particles (Eq. 8): t_c/10 = 6.14e-5 s.
  expectRejected("name = \"x\"\n[protocol]\ntime_step_s = 1e-4\n",
                 {"bad.toml:3:", "protocol.time_step_s = 0.0001 (bad.toml:3)", "t_c/10 = 6.1",
                  "material.contact.normal_stiffness = 110 (default)"});
  expectRejected("name = \"x\"\n[material.contact]\nnormal_damping = 1\n",
                 {"bad.toml:3:", "material.contact.normal_damping = 1", "overdamped"});
  expectRejected("name = \"x\"\n[output]\nvtk_interval_s = 1e-6\n",
                 {"bad.toml:3:", "output.vtk_interval_s = 1e-06", "at least one time step, 1.2"});
  EXPECT_NO_THROW(configFromText("name = \"x\"\n[protocol]\ntime_step_s = 6e-5\n", "ok.toml"));
}

TEST(ConfigRules, EveryViolationIsReportedAtOnce) {
  try {
    configFromText("name = \"x\"\n[cell]\nsector_angle_deg = 200\nfill_height_mm = 3\n"
                   "[averaging]\nstart_s = 5\nend_s = 4\n", "many.toml");
    FAIL() << "accepted";
  } catch (const ConfigError& error) {
    const std::string m = error.what();
    // The first line is the message a single violation gives; one line per rule.
    EXPECT_EQ(m.find("many.toml:7: averaging.start_s = 5"), 0u) << m;
    EXPECT_NE(m.find("\nmany.toml:4: cell.fill_height_mm = 3"), std::string::npos) << m;
    EXPECT_NE(m.find("\nmany.toml:3: cell.sector_angle_deg = 200"), std::string::npos) << m;
  }
}

TEST(ConfigReader, UnknownKeySuggestsTheClosest) {
  expectRejected("name = \"x\"\n[material.contact]\nfriction_coeficient = 0.1\n",
                 {"bad.toml:3:", "unknown key 'material.contact.friction_coeficient'",
                  "did you mean 'material.contact.friction_coefficient'"});
  expectRejected("name = \"x\"\n[materials]\ndensity = 2000\n",
                 {"bad.toml:2:", "unknown table [materials]", "did you mean 'material'"});
  expectRejected("name = \"x\"\n[cell]\ncolour = \"red\"\n",
                 {"bad.toml:3:", "unknown key 'cell.colour'", "inner_radius_mm"});
}

TEST(ConfigReader, SyntaxErrorGivesLineAndColumn) {
  expectRejected("name = \"x\"\n[cell\n", {"bad.toml:2:", "TOML syntax error"});
}

TEST(ConfigReader, BaseFileIsInheritedAndOverridden) {
  const fs::path folder = freshFolder("base");
  fs::create_directories(folder / "variants");
  writeFile(folder / "quick.toml",
            "name = \"quick\"\n[cell]\nsector_angle_deg = 30\n[material.contact]\nfriction_coefficient = 0.5\n");
  writeFile(folder / "variants" / "wet.toml",
            "base = \"../quick.toml\"\nname = \"wet\"\n[material.capillary]\nlaw = \"willett_simple\"\n"
            "bridge_volume_nl = 4.2\ncontact_angle_deg = 0\n[material.contact]\nfriction_coefficient = 0.2\n");
  const RunConfig c = loadConfig((folder / "variants" / "wet.toml").string());
  EXPECT_EQ(c.name, "wet");
  EXPECT_EQ(c.cell.sectorAngle.degrees(), 30.0);                      // from the base
  EXPECT_EQ(c.material.contact.tangential.friction, 0.2);       // overridden
  EXPECT_EQ(c.material.capillary.law, CapillaryLaw::willettSimple);
  EXPECT_EQ(c.sourceText.find("\nbase ="), std::string::npos);     // resolved: self-contained
  EXPECT_EQ(configFromText(c.sourceText, "copy.toml").cell.sectorAngle.degrees(), 30.0);
  fs::remove_all(folder);
}

TEST(ConfigReader, BadBaseFileIsRejected) {
  const fs::path folder = freshFolder("badbase");
  writeFile(folder / "quick.toml", "name = \"quick\"\n[cell]\nsector_angle_deg = 400\n");
  writeFile(folder / "a.toml", "base = \"b.toml\"\nname = \"a\"\n");
  writeFile(folder / "b.toml", "base = \"a.toml\"\nname = \"b\"\n");
  const std::string q = (folder / "quick.toml").string();
  auto rejected = [&](const std::string& file, std::initializer_list<std::string> parts) {
    try {
      loadConfig((folder / file).string());
      FAIL() << file << " accepted";
    } catch (const ConfigError& error) {
      for (const std::string& part : parts) {
        EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
      }
    }
  };
  writeFile(folder / "typo.toml", "name = \"t\"\nbase = \"quik.toml\"\n");
  rejected("typo.toml", {"typo.toml:2:", "no such file", "did you mean 'quick.toml'"});
  rejected("a.toml", {"cycle"});
  // An error inside the base names the base file and its line.
  writeFile(folder / "child.toml", "base = \"quick.toml\"\nname = \"c\"\n");
  rejected("child.toml", {q + ":3:", "cell.sector_angle_deg = 400", "(0, 360]"});
  writeFile(folder / "number.toml", "base = 3\nname = \"n\"\n");
  rejected("number.toml", {"number.toml:1:", "base = 3", "wrong type"});
  rejected("absent.toml", {"absent.toml", "no such configuration file"});
  fs::remove_all(folder);
}

TEST(ConfigReader, EveryKeyIsDocumented) {
  const char* root = std::getenv("WETGRAN_SOURCE_DIR");
  ASSERT_NE(root, nullptr) << "run through ctest (sets WETGRAN_SOURCE_DIR)";
  std::ifstream in(fs::path(root) / "docs" / "configuration.md");
  ASSERT_TRUE(in) << "docs/configuration.md missing";
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(doc.find(configReferenceTable()), std::string::npos)
      << "docs/configuration.md's key tables are out of date: paste `wetgran-dem keys`";
}
