// rsec scenario info <name|path.cfg>
#include <cstdio>

#include "common/commands.h"
#include "rsec/core/stopwatch.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"

namespace rsec::app {

namespace {

// Single-thread validity checks per second on uniform random states.
double checksPerSecond(const Scenario& s) {
  Rng rng(mixBits(1));
  const Stopwatch clock;
  std::size_t n = 0;
  double elapsed = 0;
  while (elapsed < 1.0) {
    for (int i = 0; i < 256; ++i, ++n) s.world->isValid(s.space.sampleUniform(rng));
    elapsed = clock.seconds();
  }
  return static_cast<double>(n) / elapsed;
}

int info(const std::string& which) {
  const Scenario s = loadScenario(which, EndpointCheck::Skip);
  const auto& b = s.space.bounds();
  const bool start_ok = s.world->isValid(s.start), goal_ok = s.world->isValid(s.goal);
  std::printf("scenario      %s (%s)\n", s.name.c_str(), s.source.c_str());
  std::printf("triangles     robot %zu, world %zu\n", s.world->robotTriangles(), s.world->environmentTriangles());
  std::printf("bounds        [%g, %g] x [%g, %g] x [%g, %g], diagonal %g\n", b.min.x(), b.max.x(), b.min.y(),
              b.max.y(), b.min.z(), b.max.z(), b.diagonal());
  std::printf("start         (%g, %g, %g) %s\n", s.start.t.x(), s.start.t.y(), s.start.t.z(),
              start_ok ? "valid" : "INVALID");
  std::printf("goal          (%g, %g, %g) %s\n", s.goal.t.x(), s.goal.t.y(), s.goal.t.z(), goal_ok ? "valid" : "INVALID");
  std::printf("checks/s      %.0f (one thread, uniform random states)\n", checksPerSecond(s));
  if (!start_ok) throw InputError(s.source, "start", "start pose is in collision or out of bounds");
  if (!goal_ok) throw InputError(s.source, "goal", "goal pose is in collision or out of bounds");
  return 0;
}

}  // namespace

void addScenarioCommand(CLI::App& app, Run& run) {
  auto* cmd = app.add_subcommand("scenario", "Inspect a scenario");
  cmd->require_subcommand(1);
  auto* info_cmd = cmd->add_subcommand(
      "info", "Print triangle counts, bounds, start/goal validity and collision checks per second");
  auto which = std::make_shared<std::string>();
  info_cmd->add_option("scenario", *which, "Built-in name (easy, cubicles, bugtrap, alpha) or path to a .cfg")
      ->required();
  info_cmd->callback([&run, which] { run = [which] { return info(*which); }; });
}

}  // namespace rsec::app
