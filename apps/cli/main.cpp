// rsec: build, sparsify and evaluate motion-planning roadmaps.
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <cstdio>
#include <memory>

#include "common/commands.h"
#include "common/help_formatter.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/io/errors.h"
#include "rsec/io/urdf_robot.h"

int main(int argc, char** argv) {
  CLI::App app{"rsec: roadmap sparsification by edge contraction (RSEC), with PRM* generation, the SPANNER "
               "baseline and evaluation.\nExit codes: 0 success, 1 a check or run failed or an output could not be written, 2 bad input."};
  app.formatter(std::make_shared<rsec::app::WrappingFormatter>());
  app.set_version_flag("--version", "rsec " + rsec::rsecVersion());
  app.require_subcommand(1);
  app.fallthrough();  // --threads may follow the subcommand
  int threads = tbb::info::default_concurrency();
  app.add_option("--threads", threads, "Worker threads for the parallel stages (default: all cores)")
      ->check(CLI::Range(1, 1024));
  app.add_option_function<std::string>(
      "--package-path", [](const std::string& roots) { rsec::setPackagePath(roots); },
      "Where a URDF's package://NAME/... meshes are found: ROOT/NAME for each ROOT of this colon-separated list "
      "(default: ROS_PACKAGE_PATH's roots, else the URDF's folder and each folder above it)");
  rsec::app::Run run;
  rsec::app::addScenarioCommand(app, run);
  rsec::app::addGenerateCommand(app, run);
  rsec::app::addRoadmapCommand(app, run);
  rsec::app::addSparsifyCommand(app, run);
  rsec::app::addRepairCommand(app, run);
  rsec::app::addEvaluateCommand(app, run);
  rsec::app::addPlanCommand(app, run);
  rsec::app::addRevalidateCommand(app, run);
  rsec::app::addBatchCommand(app, run);
  rsec::app::addInteropCommands(app, run);
  rsec::app::addViewCommand(app, run);
  rsec::app::addBenchCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "rsec: error: %s\nRun with --help for more information.\n", e.what());
    return 2;
  }
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  try {
    return run();
  } catch (const rsec::InputError& e) {
    std::fprintf(stderr, "rsec: error: %s\n", e.what());
    return 2;
  } catch (const rsec::SettingsError& e) {
    std::fprintf(stderr, "rsec: error: %s\n", e.what());
    return 2;
  } catch (const rsec::OutputError& e) {
    std::fprintf(stderr, "rsec: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rsec: failed: %s\n", e.what());
    return 1;
  }
}
