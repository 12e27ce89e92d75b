#include "common/json_records.h"

#include "rsec/io/errors.h"

namespace rsec::app {

nlohmann::json toJson(const LazyFigures& f) {
  return {{"vertices_checked", f.vertices_checked}, {"vertices_refused", f.vertices_refused},
          {"edges_checked", f.edges_checked},       {"edges_refused", f.edges_refused},
          {"joins_checked", f.joins_checked},       {"joins_refused", f.joins_refused},
          {"searches", f.searches}};
}

nlohmann::json toJson(const RevalidationFigures& f) {
  return {{"vertices", f.vertices},
          {"edges", f.edges},
          {"lost_vertices", f.lost_vertices},
          {"blocked_edges", f.blocked_edges},
          {"lost_edges", f.lost_edges},
          {"lost_originals", f.lost_originals},
          {"restored_vertices", f.restored_vertices},
          {"restored_edges", f.restored_edges},
          {"components_before", f.components_before},
          {"components_after", f.components_after},
          {"largest_component_before", f.largest_component_before},
          {"largest_component_after", f.largest_component_after},
          {"collision_checks", f.checks.collision},
          {"distance_queries", f.checks.distance}};
}

JsonFields JsonFields::at(const char* key) const {
  if (!j_.contains(key) || !j_[key].is_object()) fail(key, "missing or not an object");
  return {file_, j_[key], prefix_ + key + "."};
}
std::vector<JsonFields> JsonFields::objects(const char* key) const {
  if (!j_.contains(key) || !j_[key].is_array()) fail(key, "missing or not an array");
  std::vector<JsonFields> out;
  const auto& a = j_[key];
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string item = std::string(key) + "[" + std::to_string(i) + "]";
    if (!a[i].is_object()) fail(item, "not an object");
    out.emplace_back(file_, a[i], prefix_ + item + ".");
  }
  return out;
}
double JsonFields::number(const char* key) const {
  if (!j_.contains(key) || !j_[key].is_number()) fail(key, "missing or not a number");
  return j_[key].get<double>();
}
std::uint64_t JsonFields::whole(const char* key) const {
  if (!j_.contains(key) || !j_[key].is_number_unsigned()) fail(key, "missing or not a whole number");
  return j_[key].get<std::uint64_t>();
}
std::string JsonFields::text(const char* key) const {
  if (!j_.contains(key) || !j_[key].is_string()) fail(key, "missing or not a string");
  return j_[key].get<std::string>();
}
const nlohmann::json& JsonFields::raw(const char* key) const {
  if (!j_.contains(key)) fail(key, "missing");
  return j_[key];
}
void JsonFields::fail(const std::string& key, const std::string& what) const {
  throw InputError(file_, prefix_ + key, what);
}

nlohmann::json toJson(const PrmSettings& s, int dof) {
  nlohmann::json j{{"vertices", s.vertices}, {"seed", s.seed}};
  // `connect` only when it is not the k-nearest default, so that older files' parameters still match.
  if (s.connect != PrmConnect::KNearest) j["connect"] = toString(s.connect);
  else if (s.radius) j["radius"] = *s.radius;
  else j["k"] = s.effectiveK(dof);
  return j;
}

nlohmann::json toJson(const RoadmapEvaluation& e) {
  return {{"vertices", e.vertices},         {"edges", e.edges},
          {"size", e.size},                 {"answered_share", e.answered_share},
          {"connectivity", e.connectivity}, {"mean_query_seconds", e.mean_query_seconds},
          {"collision_checks", e.checks.collision}, {"distance_queries", e.checks.distance}};
}

nlohmann::json toJson(const Comparison& c) {
  nlohmann::json queries = nlohmann::json::array();
  for (const auto& q : c.queries) {
    nlohmann::json one{{"query", q.query}, {"original", q.original}, {"sparse", q.sparse}};
    if (q.joined_alike) one["joined_alike"] = *q.joined_alike;
    queries.push_back(std::move(one));
  }
  nlohmann::json out{{"path_degradation", c.path_degradation},
                     {"mean_query_ratio", c.mean_query_ratio},
                     {"p95_query_ratio", c.p95_query_ratio},
                     {"worst_query_ratio", c.worst_query_ratio},
                     {"worst_long_query_ratio", c.worst_long_query_ratio},
                     {"worst_query_share", c.worst_query_share},
                     {"common_answered", c.common_answered},
                     {"compression", c.compression},
                     {"vertex_share", c.vertex_share},
                     {"edge_share", c.edge_share},
                     {"queries", queries}};
  if (c.join_excess_share) out["join_excess_share"] = *c.join_excess_share;
  return out;
}

RoadmapEvaluation evaluationFromJson(const JsonFields& j) {
  RoadmapEvaluation e;
  e.vertices = j.whole("vertices"), e.edges = j.whole("edges");
  e.answered_share = j.number("answered_share"), e.connectivity = j.number("connectivity");
  e.mean_query_seconds = j.number("mean_query_seconds");
  if (j.has("size")) e.size = j.number("size");
  if (j.has("collision_checks")) e.checks.collision = j.whole("collision_checks");
  if (j.has("distance_queries")) e.checks.distance = j.whole("distance_queries");
  return e;
}

Comparison comparisonFromJson(const JsonFields& j) {
  Comparison c;
  c.compression = j.number("compression"), c.path_degradation = j.number("path_degradation");
  c.mean_query_ratio = j.number("mean_query_ratio"), c.worst_query_ratio = j.number("worst_query_ratio");
  if (j.has("worst_query_share")) c.worst_query_share = j.number("worst_query_share");
  if (j.has("common_answered")) c.common_answered = j.whole("common_answered");
  if (j.has("vertex_share")) c.vertex_share = j.number("vertex_share");
  if (j.has("edge_share")) c.edge_share = j.number("edge_share");
  // Files before rsec 0.3 have no per-query figures.
  if (j.has("p95_query_ratio")) c.p95_query_ratio = j.number("p95_query_ratio");
  if (j.has("worst_long_query_ratio")) c.worst_long_query_ratio = j.number("worst_long_query_ratio");
  if (j.has("join_excess_share")) c.join_excess_share = j.number("join_excess_share");
  if (j.has("queries"))
    for (const JsonFields& q : j.objects("queries"))
      c.queries.push_back({q.whole("query"), q.number("original"), q.number("sparse"),
                           q.has("joined_alike") ? std::optional(q.number("joined_alike")) : std::nullopt});
  return c;
}

nlohmann::json toJson(const AttemptProfile& p, const RoadmapGraph& g) {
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
