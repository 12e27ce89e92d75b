#include "common/repair.h"

#include <nlohmann/json.hpp>

#include "common/roadmap_files.h"
#include "rsec/io/errors.h"

namespace rsec::app {

namespace {

// The hybrid's RSEC stage starts from the spanner's output, which its file
// does not hold, so only rsec's and relaxed's contractions qualify.
nlohmann::json repairableParameters(const StoredRoadmap& original, const std::string& original_name,
                                    const StoredRoadmap& sparse, const std::string& sparse_name) {
  const std::string& made_by = sparse.info.generator;
  if (made_by != "rsec" && made_by != "relaxed")
    throw InputError(sparse_name, "attribute generator", "is " + made_by + "; the repair follows rsec or relaxed");
  nlohmann::json params = nlohmann::json::parse(sparse.info.parameters);
  if (params.contains("repair_stretch"))
    throw InputError(sparse_name, "attribute parameters: repair_stretch",
                     "already repaired (" + params["repair_stretch"].dump() + ")");
  const auto vertices = recordedNumber(sparse.info, sparse_name, "input_vertices");
  const auto edges = recordedNumber(sparse.info, sparse_name, "input_edges");
  if (vertices != static_cast<double>(original.roadmap.vertexCount()) ||
      edges != static_cast<double>(original.roadmap.edgeCount()))
    throw InputError(sparse_name, "attribute parameters: input_vertices, input_edges",
                     "it was made from a roadmap of another size than " + original_name);
  if (sparse.info.scenario_hash != original.info.scenario_hash)
    throw InputError(sparse_name, "attribute scenario_hash", "another scenario than " + original_name + "'s");
  return params;
}

}  // namespace

RepairedRoadmap repairStored(const StoredRoadmap& original, const std::string& original_name, StoredRoadmap sparse,
                             const std::string& sparse_name, const Scenario& scenario, const Executor& executor,
                             double stretch, std::size_t training_queries, const ProgressFn& progress) {
  StretchRepairSettings settings{.stretch = stretch, .training_queries = training_queries};
  settings.validate();
  nlohmann::json params = repairableParameters(original, original_name, sparse, sparse_name);
  settings.seed = static_cast<std::uint64_t>(recordedNumber(sparse.info, sparse_name, "seed").value_or(1));
  if (progress) progress(Progress{"repairing stretch", 0, 0, "every pair of remaining vertices"});
  RepairedRoadmap out{{{}, sparse.info}, {}};
  out.stored.roadmap = repairStretch(scenario, original.roadmap, std::move(sparse.roadmap), executor, settings, &out.stats);
  params["repair_stretch"] = stretch;
  if (training_queries) params["repair_queries"] = training_queries;
  out.stored.info.parameters = params.dump();
  out.stored.info.rsec_version = rsecVersion();
  return out;
}

}  // namespace rsec::app
