// wetgran-dem: the DEM rheometer's command. Subcommands:
//   run CONFIG --out DIR [--threads N] [--overwrite]   simulate fill -> settle -> shear
//   resume DIR                                          continue from DIR/checkpoint.h5
//   check CONFIG [--print]                              validate a configuration only
//   capillary-validation [CONFIG] --out DIR             the paper's Fig. 7 test, as CSV
//   coarse-grain RUN [--config FILE] [--out FILE]       snapshots -> fields.h5 (off-line)
//   keys                                                the configuration keys (Markdown)
// Exit status: 0 done, 1 error, 2 invalid configuration, 130 stopped by Ctrl-C/SIGTERM
// (a checkpoint was written; `resume` continues).
#include <CLI/CLI.hpp>

#include <iostream>

#include "dem/app/capillaryValidationCommand.hpp"
#include "dem/app/coarseGrainCommand.hpp"
#include "dem/app/runDriver.hpp"
#include "dem/app/stopSignal.hpp"
#include "dem/experiments/capillaryBridge/capillaryBridgeConfig.hpp"
#include "dem/config/configReader.hpp"
#include "dem/config/configWriter.hpp"
#include "common/version.hpp"

using namespace wetgran::dem;

int main(int argc, char** argv) {
  CLI::App cli{"wetgran-dem " + wetgran::versionString() +
               ": DEM rheometer for weakly wetted granular materials (split-bottom ring shear cell)"};
  cli.set_version_flag("--version", wetgran::versionString());
  cli.require_subcommand(1);

  std::string config, out, runFolder, cgConfig, cgOut;
  int threads = -1;
  bool overwrite = false, print = false;
  long long stopAfter = -1;

  CLI::App* run = cli.add_subcommand("run", "simulate fill, settle and shear of CONFIG into --out DIR");
  run->add_option("CONFIG", config, "TOML configuration, e.g. cases/dem/quick.toml")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out, "run folder (created if needed)")->required();
  run->add_option("--threads", threads, "OpenMP threads (overrides the file's threads; 0 = all cores)")
      ->check(CLI::Range(0, 1024));
  run->add_flag("--overwrite", overwrite, "start afresh in a folder that already holds a run");
  run->add_option("--stop-after-steps", stopAfter,
                  "stop (with a checkpoint) after this many steps, as Ctrl-C would")
      ->check(CLI::NonNegativeNumber);

  CLI::App* resume = cli.add_subcommand("resume", "continue the run in DIR from its checkpoint");
  resume->add_option("DIR", runFolder, "run folder")->required()->check(CLI::ExistingDirectory);
  resume->add_option("--stop-after-steps", stopAfter, "stop again after this many steps")
      ->check(CLI::NonNegativeNumber);

  CLI::App* check = cli.add_subcommand("check", "validate CONFIG without running it");
  check->add_option("CONFIG", config, "TOML configuration")->required();
  check->add_flag("--print", print, "print the resolved configuration (every key)");

  CLI::App* capillary = cli.add_subcommand(
      "capillary-validation", "two spheres pulled apart through a liquid bridge (paper Fig. 7), as CSV");
  capillary->add_option("CONFIG", config, "e.g. cases/dem/capillary_validation.toml (default: the paper's set-up)");
  capillary->add_option("--out", out, "folder for capillary_force.csv and rupture.csv")->required();

  CLI::App* coarse = cli.add_subcommand("coarse-grain", "time-average RUN/snapshots into RUN/fields.h5");
  coarse->add_option("RUN", runFolder, "run folder")->required()->check(CLI::ExistingDirectory);
  coarse->add_option("--config", cgConfig, "configuration whose [averaging] and [cell] apply (default RUN/config.toml)");
  coarse->add_option("--out", cgOut, "fields file (default RUN/fields.h5)");

  CLI::App* keys = cli.add_subcommand("keys", "print every configuration key (docs/configuration.md)");

  CLI11_PARSE(cli, argc, argv);

  try {
    app::DriverOptions options;
    options.overwrite = overwrite;
    options.stopAfterSteps = stopAfter;
    if (*run) {
      RunConfig c = loadConfig(config);
      if (threads >= 0) c.threads = threads;
      app::installStopHandlers();
      return app::startRun(c, out, options) == app::RunOutcome::stopped ? 130 : 0;
    }
    if (*resume) {
      app::installStopHandlers();
      return app::resumeRun(runFolder, options) == app::RunOutcome::stopped ? 130 : 0;
    }
    if (*check) {
      const RunConfig c = loadConfig(config);
      if (print) {
        std::cout << c.sourceText;  // the resolved text, as a run writes it
      } else {
        std::cout << config << ": valid (run '" << c.name << "')" << std::endl;
      }
      return 0;
    }
    if (*capillary) {
      app::capillaryValidationCommand(config, out, std::cout);
      return 0;
    }
    if (*coarse) {
      app::coarseGrainRun(runFolder, app::CoarseGrainOptions{cgConfig, cgOut}, std::cout);
      return 0;
    }
    if (*keys) {
      std::cout << configReferenceTable() << capillaryValidationReferenceTable();
      return 0;
    }
  } catch (const ConfigError& error) {
    std::cerr << "wetgran-dem: " << error.what() << std::endl;
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "wetgran-dem: " << error.what() << std::endl;
    return 1;
  }
  return 0;
}
