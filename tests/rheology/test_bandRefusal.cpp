// wetgran-fit refuses the fields of a failed experiment (issue 10, item 3): every
// subcommand that reads DEM cells refuses a fields file whose shear-band verdict is a
// failure, naming the file and the verdict and the override; with --accept-failed-band
// it fits and warns on stderr and in the report; a file without a verdict (written before
// it) is fitted with a note; a cells.csv takes the verdict of the fields file beside it.
#include <gtest/gtest.h>

#include <fstream>

#include "fitCommand.hpp"
#include "hdf5Fixture.hpp"
#include "syntheticData.hpp"
#include "tempFolder.hpp"

using namespace wetgran::rheology;
using namespace wetgran::rheology::fixtures;

namespace {

namespace verdict = wetgran::fieldsLayout::verdict;
const char* failedText = "no band: the material over the static bottom turns with the outer wall (omega/Omega = 0.91)";

std::filesystem::path fieldsWith(const TempFolder& dir, const std::string& code, const std::string& text) {
  const auto file = dir.path() / "fields.h5";
  fixtures::writeCellTableHdf5(file, fixtures::muICells({}, 200, 0.01, 5), {}, code, text);
  return file;
}

CommandRun fit(const std::string& command, const std::filesystem::path& input, const std::filesystem::path& out,
               const std::string& extra = "") {
  return wetgranFit(command + " " + input.string() + " --min-strain-rate-fraction 0 -o " + out.string() + extra,
                    out.parent_path() / (out.filename().string() + ".log"));
}

}  // namespace

TEST(BandRefusal, EveryCellsSubcommandRefusesAFailedExperiment) {
  TempFolder dir;
  const auto file = fieldsWith(dir, verdict::turnsWithOuterWall, failedText);
  for (const char* command : {"muI", "friction", "table", "powerlaw", "piecewise"}) {
    const auto out = dir.path() / (std::string(command) + "_out");
    const CommandRun r = fit(command, file, out);
    EXPECT_NE(r.status, 0) << command << ": " << r.output;
    EXPECT_NE(r.output.find(file.string() + " is a failed experiment (shear-band verdict turnsWithOuterWall): " +
                            failedText),
              std::string::npos)
        << command << ": " << r.output;
    EXPECT_NE(r.output.find("--accept-failed-band"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out / "report.md")) << command;
    EXPECT_FALSE(std::filesystem::exists(out / "flowRule")) << command;
  }
}

TEST(BandRefusal, OverrideFitsAndWarnsInOutputAndReport) {
  TempFolder dir;
  const auto file = fieldsWith(dir, verdict::leavesGap, "the band leaves the gap (14.7 mm, 60 mm) at z = 7.5 mm");
  const auto out = dir.path() / "out";
  const CommandRun r = fit("friction", file, out, " --accept-failed-band");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string warning = file.string() + " is a failed experiment (shear-band verdict leavesGap): the band "
                              "leaves the gap (14.7 mm, 60 mm) at z = 7.5 mm; fitted anyway (--accept-failed-band)";
  EXPECT_NE(r.output.find("wetgran-fit: warning: " + warning), std::string::npos) << r.output;
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("- " + warning), std::string::npos) << report;
  EXPECT_TRUE(std::filesystem::exists(out / "flowRule"));
}

TEST(BandRefusal, BandIsFittedAndSaidOlderFilesWithANote) {
  TempFolder dir;
  const auto band = fieldsWith(dir, verdict::band, "band: R_c = 44 mm at z = 4.5 mm to 41 mm at z = 16.5 mm");
  const CommandRun good = fit("muI", band, dir.path() / "band_out");
  ASSERT_EQ(good.status, 0) << good.output;
  EXPECT_NE(good.output.find("shear-band verdict of " + band.string() + ": band: band: R_c = 44 mm"),
            std::string::npos)
      << good.output;
  EXPECT_EQ(good.output.find("failed experiment"), std::string::npos) << good.output;

  const auto old = fieldsWith(dir, "", "");
  const CommandRun r = fit("muI", old, dir.path() / "old_out");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("shear-band verdict of " + old.string() + ": none recorded"), std::string::npos)
      << r.output;
  EXPECT_NE(slurp(dir.path() / "old_out" / "report.md").find("none recorded"), std::string::npos);
}

// cells.csv carries no verdict of its own: the fields.h5 written beside it decides.
TEST(BandRefusal, CellsCsvTakesTheVerdictOfItsFieldsFile) {
  TempFolder dir;
  fieldsWith(dir, verdict::fitsFailed, "band fits failed in 9 of 11 rows");
  const CellTable t = fixtures::muICells({}, 200, 0.01, 5);
  std::ofstream csv(dir.path() / "cells.csv");
  csv << "r,z,phi,gammadot,tau,p,eta,I,mu,count,flags\n";
  for (std::size_t i = 0; i < t.size(); ++i) {
    csv << t.r[i] << ',' << t.z[i] << ',' << t.phi[i] << ',' << t.gammadot[i] << ',' << t.tau[i] << ',' << t.p[i]
        << ',' << t.eta[i] << ',' << t.I[i] << ',' << t.mu[i] << ',' << t.count[i] << ',' << t.flags[i] << '\n';
  }
  csv.close();
  const CommandRun r = fit("friction", dir.path() / "cells.csv", dir.path() / "out");
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find((dir.path() / "cells.csv").string() + " (from " + (dir.path() / "fields.h5").string() +
                          ") is a failed experiment (shear-band verdict fitsFailed)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(fieldsFileBeside("run/STEM.cells.csv"), std::filesystem::path("run/STEM.h5"));
  EXPECT_EQ(fieldsFileBeside("run/other.csv"), std::filesystem::path());
}
