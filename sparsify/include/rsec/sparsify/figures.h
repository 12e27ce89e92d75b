#pragma once
// A run's figures as its stats struct lists them (forEachFigure): the
// command line prints them and a job file records them from that one list.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace rsec::sparsify {

struct Figures {
  using Value = std::variant<std::uint64_t, double, bool>;
  std::vector<std::pair<std::string, Value>> values;
  std::vector<std::pair<std::string, Figures>> parts;  // a group of its own, e.g. the contraction checks

  bool empty() const { return values.empty() && parts.empty(); }
  // {name: value, ..., part: {...}}
  nlohmann::json toJson() const;
  // One line per group: "attempts 5, contractions 3", then "checks: drift_failures 1, ...".
  std::vector<std::string> lines() const;
};

// The figures of a stats struct S with
//   template <class F> void forEachFigure(F&& f) const { f("name", field); ... }
// where a field is a number, a flag, or a struct that lists its own.
template <class S>
Figures figuresOf(const S& stats) {
  Figures out;
  stats.forEachFigure([&out](const char* name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, bool>) out.values.emplace_back(name, value);
    else if constexpr (std::is_floating_point_v<T>) out.values.emplace_back(name, static_cast<double>(value));
    else if constexpr (std::is_integral_v<T>) out.values.emplace_back(name, static_cast<std::uint64_t>(value));
    else out.parts.emplace_back(name, figuresOf(value));
  });
  return out;
}

}  // namespace rsec::sparsify
