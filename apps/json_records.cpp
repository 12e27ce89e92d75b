#include "json_records.h"

namespace rsec::app {

nlohmann::json toJson(const PrmSettings& s) {
  nlohmann::json j{{"vertices", s.vertices}, {"seed", s.seed}};
  // `connect` only when it is not the k-nearest default, so that older files' parameters still match.
  if (s.connect != PrmConnect::KNearest) j["connect"] = toString(s.connect);
  else if (s.radius) j["radius"] = *s.radius;
  else j["k"] = s.effectiveK();
  return j;
}

nlohmann::json toJson(const RsecSettings& s) {
  nlohmann::json j{{"method", "rsec"},
                   {"drift", s.drift},
                   {"point", toString(s.point)},
                   {"heuristic", toString(s.heuristic)},
                   {"reinsert", toString(s.reinsert)},
                   {"seed", s.seed}};
  if (s.reinsert == Reinsertion::Changed) j["redraws"] = s.redraws;
  if (s.relax > 0) j["relax"] = s.relax, j["relax_stretch"] = s.relax_stretch;
  if (s.max_stretch) j["max_stretch"] = *s.max_stretch;
  if (s.target_compression) j["target_compression"] = *s.target_compression;
  if (s.max_seconds) j["max_seconds"] = *s.max_seconds;
  return j;
}

nlohmann::json toJson(const Spars2Settings& s) {
  nlohmann::json j{{"method", "spars2"},
                   {"stretch", s.stretch},
                   {"sparse_delta", s.sparse_delta},
                   {"dense_delta", s.dense_delta},
                   {"max_failures", s.max_failures},
                   {"seed", s.seed}};
  if (s.max_seconds) j["max_seconds"] = *s.max_seconds;
  return j;
}

nlohmann::json spannerParameters(const std::string& method, const SpannerSettings& s) {
  if (method == "greedy_spanner") return {{"method", method}, {"stretch", s.stretch}};
  return {{"method", method}, {"k", s.k}, {"seed", s.seed}};
}

nlohmann::json toJson(const RoadmapEvaluation& e) {
  return {{"vertices", e.vertices},         {"edges", e.edges},
          {"size", e.size},                 {"answered_share", e.answered_share},
          {"connectivity", e.connectivity}, {"mean_query_seconds", e.mean_query_seconds},
          {"collision_checks", e.checks.collision}, {"distance_queries", e.checks.distance}};
}

nlohmann::json toJson(const Comparison& c) {
  return {{"path_degradation", c.path_degradation}, {"mean_query_ratio", c.mean_query_ratio},
          {"worst_query_ratio", c.worst_query_ratio},
          {"worst_query_share", c.worst_query_share}, {"common_answered", c.common_answered},
          {"compression", c.compression},           {"vertex_share", c.vertex_share},
          {"edge_share", c.edge_share}};
}

nlohmann::json toJson(const AttemptProfile& p, const Roadmap& g) {
  nlohmann::json tries = nlohmann::json::array(), kinds = nlohmann::json::object(), changes = nlohmann::json::object();
  for (const auto& [n, t] : p.byTry()) tries.push_back({{"tries_before", n}, {"attempts", t.attempts}, {"contracted", t.contracted}});
  const auto never = p.neverContracted(g);
  for (int o = 0; o < AttemptProfile::kOutcomes; ++o) {
    const auto outcome = static_cast<AttemptProfile::Outcome>(o);
    const auto& c = p.cost(outcome);
    kinds[AttemptProfile::name(outcome)] = {{"attempts", c.attempts}, {"collision_checks", c.collision_checks},
                                            {"distance_queries", c.distance_queries}, {"seconds", c.seconds},
                                            {"edges_left_refused_so", never[o]}};
  }
  for (int c = 0; c < AttemptProfile::kChanges; ++c)
    changes[AttemptProfile::name(static_cast<AttemptProfile::Change>(c))] = p.changed(static_cast<AttemptProfile::Change>(c));
  return {{"by_try", tries},
          {"by_outcome", kinds},
          {"contracted_after_failing", changes},
          {"motion_refusals_by_a_contracted_vertex", p.blockedByNewVertex()}};
}

}  // namespace rsec::app
