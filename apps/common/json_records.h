#pragma once
// PRM* settings, evaluations, comparisons and attempt profiles as the JSON
// that roadmap files (`parameters`), job files and `evaluate --json` record
// (docs/FORMAT.md), and back. One converter per type, shared by every
// command; a method's settings convert through its declared parameters
// (rsec/sparsify/method.h).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rsec/core/contraction/attempt_profile.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/revalidation/lazy_querier.h"
#include "rsec/core/revalidation/revalidation.h"

namespace rsec::app {

// Strict access to a record's keys: a missing or mistyped one is an
// InputError naming the file and the key (with the path to it: a.b.c).
class JsonFields {
 public:
  JsonFields(const std::string& file, const nlohmann::json& j, std::string prefix = "")
      : file_(file), j_(j), prefix_(std::move(prefix)) {}
  JsonFields at(const char* key) const;
  std::vector<JsonFields> objects(const char* key) const;  // an array of objects
  double number(const char* key) const;
  std::uint64_t whole(const char* key) const;
  std::string text(const char* key) const;
  bool has(const char* key) const { return j_.contains(key); }
  const nlohmann::json& raw(const char* key) const;  // present, any type
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }

 private:
  const std::string& file_;
  const nlohmann::json& j_;
  std::string prefix_;
};

// What a lazy planner's checks found (plan --lazy, bench --roadmap) and what
// a revalidation lost and restored (revalidate).
nlohmann::json toJson(const LazyFigures& f);
nlohmann::json toJson(const RevalidationFigures& f);

// `dof`: the space's, for PRM*'s k.
nlohmann::json toJson(const PrmSettings& s, int dof = SE3Space::kDof);
nlohmann::json toJson(const RoadmapEvaluation& e);  // without the per-query lengths
nlohmann::json toJson(const Comparison& c);
// What the tables need is required; the rest (keys older files lack) is read when there.
RoadmapEvaluation evaluationFromJson(const JsonFields& j);
Comparison comparisonFromJson(const JsonFields& j);
// `g`: the roadmap the attempts ended with (for the edges never contracted).
nlohmann::json toJson(const AttemptProfile& p, const RoadmapGraph& g);

}  // namespace rsec::app
