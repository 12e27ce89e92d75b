// rsec roadmap check FILE: re-validate a stored roadmap independently.
// rsec roadmap info FILE: what a file holds.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "common/commands.h"
#include "common/json_records.h"
#include "common/roadmap_files.h"
#include "rsec/sparsify/registry.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string file;
  std::optional<std::string> scenario;
  bool structure_only = false;
};

// The drift bound a sparsified roadmap promises, from its recorded parameters.
std::optional<double> recordedDrift(const RoadmapInfo& info, const std::string& path, double diagonal) {
  const auto names = sparsify::methodNames();
  if (std::ranges::find(names, info.generator) == names.end() ||
      sparsify::methodNamed(info.generator).vertices() != sparsify::VertexKind::Contracts)
    return std::nullopt;
  const auto drift = recordedNumber(info, path, "drift");
  return drift ? std::optional(*drift * diagonal) : std::nullopt;
}

template <class Sc>
int checkIn(const Options& o, const Sc& scenario, const BasicStoredRoadmap<typename Sc::Roadmap>& stored) {
  const TbbExecutor executor;
  const auto problems = checkRoadmap(scenario, stored.roadmap, executor,
                                     {!o.structure_only, recordedDrift(stored.info, o.file, scenario.diagonal())});
  for (const auto& p : problems) std::printf("%s: %s\n", o.file.c_str(), p.c_str());
  const auto sum = summarize(stored.roadmap);
  std::printf("%s %s: %zu vertices, %zu edges, %zu components, generator %s, %zu problems\n",
              problems.empty() ? "ok" : "FAILED", o.file.c_str(), sum.vertices, sum.edges,
              componentCount(stored.roadmap), stored.info.generator.c_str(), problems.size());
  return problems.empty() ? 0 : 1;
}

int check(const Options& o) {
  return withStoredRoadmap(o.file, o.scenario, [&](const auto& scenario, const auto& stored) {
    return checkIn(o, scenario, stored);
  });
}

// Compression against the roadmap it was made from, when the file records that one's size.
template <class G>
std::string compressionText(const BasicStoredRoadmap<G>& stored, const std::string& path) {
  const auto c = recordedCompression(stored, path);
  if (!c) return "unknown (the file does not record its input's size)";
  const auto vertices = recordedNumber(stored.info, path, "input_vertices");
  const auto edges = recordedNumber(stored.info, path, "input_edges");
  if (!vertices || !edges) return "1 (an original roadmap)";
  const nlohmann::json params = nlohmann::json::parse(stored.info.parameters, nullptr, false);
  const nlohmann::json input = params.value("input", nlohmann::json("?"));
  char text[256];
  std::snprintf(text, sizeof text, "%.2f against its input (%s: %.0f vertices, %.0f edges)", *c,
                input.is_string() ? input.get<std::string>().c_str() : "?", *vertices, *edges);
  return text;
}

// What a revalidated roadmap's scene took from its input (empty for another generator).
std::string revalidationText(const RoadmapInfo& info) {
  const nlohmann::json params = nlohmann::json::parse(info.parameters, nullptr, false);
  if (info.generator != "revalidate" || !params.is_object() || !params.contains("revalidation")) return {};
  const nlohmann::json& r = params["revalidation"];
  const auto count = [&](const char* key) { return r.value(key, nlohmann::json(0)).dump(); };
  return "in " + info.scenario + ", from " + params.value("input", std::string("?")) + " (" +
         params.value("input_scenario", std::string("?")) + "): lost " + count("lost_vertices") + " vertices and " +
         count("lost_edges") + " edges, restored " + count("restored_vertices") + " originals";
}

template <class G>
int infoOf(const Options& o, const BasicStoredRoadmap<G>& stored, const std::string& state_space) {
  const auto sum = summarize(stored.roadmap);
  const auto bytes = std::filesystem::file_size(o.file);
  std::printf("%s\n", o.file.c_str());
  std::printf("  vertices     %zu (descending from %zu original vertices)\n", sum.vertices,
              stored.roadmap.originalCount());
  std::printf("  edges        %zu, average degree %.1f, %zu connected components\n", sum.edges, sum.average_degree,
              componentCount(stored.roadmap));
  std::printf("  compression  %s\n", compressionText(stored, o.file).c_str());
  if (const std::string took = revalidationText(stored.info); !took.empty()) std::printf("  revalidated  %s\n", took.c_str());
  std::printf("  state space  %s\n", state_space.c_str());
  std::printf("  generator    %s (rsec %s), seed %llu\n", stored.info.generator.c_str(), stored.info.rsec_version.c_str(),
              static_cast<unsigned long long>(stored.info.seed));
  std::printf("  parameters   %s\n", stored.info.parameters.c_str());
  std::printf("  scenario     %s (hash %016llx%s%s)\n", stored.info.scenario.c_str(),
              static_cast<unsigned long long>(stored.info.scenario_hash), stored.info.scenario_path.empty() ? "" : ", ",
              stored.info.scenario_path.c_str());
  std::printf("  on disk      %.2f MB (%ju bytes)\n", static_cast<double>(bytes) / 1e6, static_cast<std::uintmax_t>(bytes));
  return 0;
}

// The file is read alone, a robot's in the joints it names: info needs no
// scenario (one whose files changed would refuse it).
int info(const Options& o) {
  const RoadmapHeader header = loadRoadmapHeader(o.file);
  if (!header.isRobot()) return infoOf(o, loadRoadmap(o.file), header.state_space);
  std::string joints;
  for (const auto& name : header.joint_names) joints += (joints.empty() ? "" : " ") + name;
  return infoOf(o, loadJointRoadmapAlone(o.file), header.state_space + " (" + joints + ")");
}

}  // namespace

void addRoadmapCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("roadmap", "Inspect stored roadmaps");
  cmd->require_subcommand(1);
  auto* check_cmd = cmd->add_subcommand(
      "check", "Re-validate a roadmap: structure, weights, provenance, vertex validity, every edge under the local "
               "planner, and the drift bound of an RSEC result. Exit 1 when a problem is found");
  check_cmd->add_option("file", o->file, "Roadmap file (.h5)")->required();
  check_cmd->add_option("--scenario,-s", o->scenario, "Scenario to check against (default: the one the file names)");
  check_cmd->add_flag("--structure-only", o->structure_only, "Skip the collision checks");
  check_cmd->callback([&run, o] { run = [o] { return check(*o); }; });
  auto* info_cmd = cmd->add_subcommand(
      "info", "What a roadmap file holds: counts, average degree, components, compression against its input, "
              "generator and parameters, scenario and hash, size on disk");
  info_cmd->add_option("file", o->file, "Roadmap file (.h5)")->required();
  info_cmd->callback([&run, o] { run = [o] { return info(*o); }; });
}

}  // namespace rsec::app
