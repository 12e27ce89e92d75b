#pragma once
// Each subcommand of `rsec` registers itself on the CLI11 app. A command
// returns the process exit code: 0 success, 1 a check or run failed or an output
// could not be written (OutputError),
// 2 bad input (InputError or SettingsError, mapped in main).
#include <CLI/CLI.hpp>
#include <functional>

#include "common/generation.h"
#include "rsec/core/world/certificates.h"

namespace rsec::app {

using Run = std::function<int()>;
// Each adds its subcommand and stores, in `run`, what to do when it is chosen.
void addScenarioCommand(CLI::App& app, Run& run);
void addGenerateCommand(CLI::App& app, Run& run);
void addRoadmapCommand(CLI::App& app, Run& run);
void addSparsifyCommand(CLI::App& app, Run& run);
void addRepairCommand(CLI::App& app, Run& run);
void addEvaluateCommand(CLI::App& app, Run& run);
void addPlanCommand(CLI::App& app, Run& run);
void addRevalidateCommand(CLI::App& app, Run& run);  // a roadmap checked in another scene
void addBatchCommand(CLI::App& app, Run& run);
void addInteropCommands(CLI::App& app, Run& run);  // import, export
void addViewCommand(CLI::App& app, Run& run);
void addBenchCommand(CLI::App& app, Run& run);  // a MoveIt problem set, by OMPL's RRTConnect

// Accepts a whole number from 0 to 2^64 - 1 written in digits only: CLI11's
// own conversion would wrap "-1" and saturate larger numbers.
const CLI::Validator& wholeNumber();

// An option whose name now means something else or nothing: given, it is
// refused (exit 2) with `now`, which names the new spelling.
void refuseRenamed(CLI::App& cmd, const std::string& old, const std::string& now);
// The same for a value of an option: `old` is refused naming `now`.
void refuseRenamedValue(CLI::Option& option, const std::string& old, const std::string& now);

// --certificates auto|on|off, the same on every command that checks motions.
void addCertificatesOption(CLI::App& cmd, CertificateMode& mode);
// --growth-checks and --expansion-checks, OMPL's PRMstar's phase budgets
// (rsec generate and rsec batch with --generator ompl).
void addOmplPhaseOptions(CLI::App& cmd, OmplPhases& phases);

}  // namespace rsec::app
