#include "common/repair.h"

#include <nlohmann/json.hpp>

#include "common/roadmap_files.h"
#include "rsec/io/errors.h"
#include "rsec/sparsify/registry.h"

namespace rsec::app {

namespace {

// The methods whose stored output the repair may follow: contracting ones
// whose stages measure against their input (sparsify/stages.h).
bool repairsLater(const std::string& name) {
  for (const auto& m : sparsify::methods())
    if (m.name() == name) return m.vertices() == sparsify::VertexKind::Contracts && m.repairsLater();
  return false;
}

nlohmann::json repairableParameters(const RoadmapInfo& original, const RoadmapGraph& original_graph,
                                    const std::string& original_name, const RoadmapInfo& sparse,
                                    const std::string& sparse_name) {
  const std::string& made_by = sparse.generator;
  if (!repairsLater(made_by)) {
    std::string takers;
    for (const auto& m : sparsify::methods())
      if (repairsLater(m.name())) takers += (takers.empty() ? "" : " or ") + m.name();
    throw InputError(sparse_name, "attribute generator", "is " + made_by + "; the repair follows " + takers);
  }
  nlohmann::json params = nlohmann::json::parse(sparse.parameters);
  if (params.contains("repair_stretch"))
    throw InputError(sparse_name, "attribute parameters: repair_stretch",
                     "already repaired (" + params["repair_stretch"].dump() + ")");
  const auto vertices = recordedNumber(sparse, sparse_name, "input_vertices");
  const auto edges = recordedNumber(sparse, sparse_name, "input_edges");
  if (vertices != static_cast<double>(original_graph.vertexCount()) ||
      edges != static_cast<double>(original_graph.edgeCount()))
    throw InputError(sparse_name, "attribute parameters: input_vertices, input_edges",
                     "it was made from a roadmap of another size than " + original_name);
  if (sparse.scenario_hash != original.scenario_hash)
    throw InputError(sparse_name, "attribute scenario_hash", "another scenario than " + original_name + "'s");
  return params;
}

}  // namespace

template <class Sc>
BasicRepairedRoadmap<typename Sc::Roadmap> repairStored(const BasicStoredRoadmap<typename Sc::Roadmap>& original,
                                                        const std::string& original_name,
                                                        BasicStoredRoadmap<typename Sc::Roadmap> sparse,
                                                        const std::string& sparse_name, const Sc& scenario,
                                                        const Executor& executor, double stretch,
                                                        std::size_t training_queries, const ProgressFn& progress) {
  const sparsify::StageSettings settings{.repair_stretch = stretch, .repair_queries = training_queries};
  settings.validate();
  nlohmann::json params =
      repairableParameters(original.info, original.roadmap, original_name, sparse.info, sparse_name);
  const auto seed = static_cast<std::uint64_t>(recordedNumber(sparse.info, sparse_name, "seed").value_or(1));
  sparsify::StageOutcome stages;
  auto repaired = sparsify::runStages(settings, scenario, original.roadmap, std::move(sparse.roadmap), executor,
                                      progress, seed, stages);
  BasicRepairedRoadmap<typename Sc::Roadmap> out{{std::move(repaired), sparse.info}, std::move(stages.figures)};
  params["repair_stretch"] = stretch;
  if (training_queries) params["repair_queries"] = training_queries;
  out.stored.info.parameters = params.dump();
  out.stored.info.rsec_version = rsecVersion();
  return out;
}

template RepairedRoadmap repairStored(const StoredRoadmap&, const std::string&, StoredRoadmap, const std::string&,
                                      const Scenario&, const Executor&, double, std::size_t, const ProgressFn&);
template BasicRepairedRoadmap<JointRoadmap> repairStored(const StoredJointRoadmap&, const std::string&,
                                                         StoredJointRoadmap, const std::string&, const RobotScenario&,
                                                         const Executor&, double, std::size_t, const ProgressFn&);

}  // namespace rsec::app
