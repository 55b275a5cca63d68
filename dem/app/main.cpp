// wetgran-dem: the DEM rheometer's command. Subcommands:
//   run CONFIG --out DIR [--threads N] [--overwrite]   simulate fill -> settle -> shear
//   resume DIR                                          continue from DIR/checkpoint.h5
//   check CONFIG [--print]                              validate a configuration only
//   capillary-validation [CONFIG] --out DIR             the paper's Fig. 7 test, as CSV
//   coarse-grain RUN [--config FILE] [--out FILE]       snapshots -> fields.h5 (off-line)
//   structure RUN [--out FILE]                          bond-orientational order of the packing
//   keys                                                the configuration keys (Markdown)
// Exit status: 0 done, 1 error, 2 invalid configuration (or one larger than the memory
// available, dem/app/memoryEstimate), 130 stopped by Ctrl-C/SIGTERM
// (a checkpoint was written; `resume` continues).
#include <CLI/CLI.hpp>

#include <iostream>

#include "dem/app/capillaryValidationCommand.hpp"
#include "dem/app/coarseGrainCommand.hpp"
#include "dem/app/memoryEstimate.hpp"
#include "dem/app/runDriver.hpp"
#include "dem/app/stopSignal.hpp"
#include "dem/app/structureCommand.hpp"
#include "dem/experiments/capillaryBridge/capillaryBridgeConfig.hpp"
#include "dem/config/configReader.hpp"
#include "dem/config/configWriter.hpp"
#include "common/version.hpp"

using namespace wetgran::dem;

namespace {

struct Arguments {
  std::string config, out, runFolder, cgConfig, cgOut;
  int threads = -1;
  bool overwrite = false, print = false;
  long long stopAfter = -1;
};

struct Commands {
  CLI::App *run, *resume, *check, *capillary, *coarse, *structure, *keys;
};

Commands addCommands(CLI::App& cli, Arguments& a) {
  Commands c{};
  c.run = cli.add_subcommand("run", "simulate fill, settle and shear of CONFIG into --out DIR");
  c.run->add_option("CONFIG", a.config, "TOML configuration, e.g. cases/dem/quick.toml")->required()->check(CLI::ExistingFile);
  c.run->add_option("--out", a.out, "run folder (created if needed)")->required();
  c.run->add_option("--threads", a.threads, "OpenMP threads (overrides the file's threads; 0 = all cores)")
      ->check(CLI::Range(0, 1024));
  c.run->add_flag("--overwrite", a.overwrite, "start afresh in a folder that already holds a run");
  c.run->add_option("--stop-after-steps", a.stopAfter,
                    "stop (with a checkpoint) after this many steps, as Ctrl-C would")
      ->check(CLI::NonNegativeNumber);

  c.resume = cli.add_subcommand("resume", "continue the run in DIR from its checkpoint");
  c.resume->add_option("DIR", a.runFolder, "run folder")->required()->check(CLI::ExistingDirectory);
  c.resume->add_option("--stop-after-steps", a.stopAfter, "stop again after this many steps")
      ->check(CLI::NonNegativeNumber);

  c.check = cli.add_subcommand("check", "validate CONFIG without running it");
  c.check->add_option("CONFIG", a.config, "TOML configuration")->required();
  c.check->add_flag("--print", a.print, "print the resolved configuration (every key)");

  c.capillary = cli.add_subcommand(
      "capillary-validation", "two spheres pulled apart through a liquid bridge (paper Fig. 7), as CSV");
  c.capillary->add_option("CONFIG", a.config, "e.g. cases/dem/capillary_validation.toml (default: the paper's set-up)");
  c.capillary->add_option("--out", a.out, "folder for capillary_force.csv and rupture.csv")->required();

  c.coarse = cli.add_subcommand("coarse-grain", "time-average RUN/snapshots into RUN/fields.h5");
  c.coarse->add_option("RUN", a.runFolder, "run folder")->required()->check(CLI::ExistingDirectory);
  c.coarse->add_option("--config", a.cgConfig, "configuration whose [averaging] and [cell] apply (default RUN/config.toml)");
  c.coarse->add_option("--out", a.cgOut, "fields file (default RUN/fields.h5)");

  c.structure = cli.add_subcommand("structure", "bond-orientational order q6 of RUN's snapshots -> RUN/structure.csv");
  c.structure->add_option("RUN", a.runFolder, "run folder")->required()->check(CLI::ExistingDirectory);
  c.structure->add_option("--out", a.cgOut, "table file (default RUN/structure.csv)");

  c.keys = cli.add_subcommand("keys", "print every configuration key (docs/configuration.md)");
  return c;
}

// The exit status of the chosen subcommand (exceptions go to main).
int dispatch(const Commands& c, const Arguments& a) {
  app::DriverOptions options;
  options.overwrite = a.overwrite;
  options.stopAfterSteps = a.stopAfter;
  if (*c.run) {
    RunConfig config = loadConfig(a.config);  // parsed, checked and converted once
    if (a.threads >= 0) config.threads = a.threads;
    app::installStopHandlers();
    return app::startRun(config, a.out, options) == app::RunOutcome::stopped ? 130 : 0;
  }
  if (*c.resume) {
    app::installStopHandlers();
    return app::resumeRun(a.runFolder, options) == app::RunOutcome::stopped ? 130 : 0;
  }
  if (*c.check) {
    const RunConfig config = loadConfig(a.config);  // the same checks as run
    app::requireMemoryFor(config);                   // and the same memory estimate
    if (a.print) {
      std::cout << config.sourceText;  // the resolved text, as a run writes it
    } else {
      std::cout << a.config << ": valid (run '" << config.name << "')" << std::endl;
    }
    return 0;
  }
  if (*c.capillary) app::capillaryValidationCommand(a.config, a.out, std::cout);
  if (*c.coarse) app::coarseGrainRun(a.runFolder, app::CoarseGrainOptions{a.cgConfig, a.cgOut}, std::cout);
  if (*c.structure) app::structureOfRun(a.runFolder, a.cgOut, std::cout);
  if (*c.keys) std::cout << configReferenceTable() << capillaryValidationReferenceTable();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"wetgran-dem " + wetgran::versionString() +
               ": DEM rheometer for weakly wetted granular materials (split-bottom ring shear cell)"};
  cli.set_version_flag("--version", wetgran::versionString());
  cli.require_subcommand(1);
  Arguments arguments;
  const Commands commands = addCommands(cli, arguments);
  CLI11_PARSE(cli, argc, argv);
  try {
    return dispatch(commands, arguments);
  } catch (const ConfigError& error) {
    std::cerr << "wetgran-dem: " << error.what() << std::endl;
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "wetgran-dem: " << error.what() << std::endl;
    return 1;
  }
}
