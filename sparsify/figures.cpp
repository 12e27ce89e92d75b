#include "rsec/sparsify/figures.h"

#include <cstdio>

namespace rsec::sparsify {

namespace {

std::string text(const Figures::Value& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "yes" : "no";
  if (const auto* n = std::get_if<std::uint64_t>(&v)) return std::to_string(*n);
  char out[32];
  std::snprintf(out, sizeof out, "%.3g", std::get<double>(v));
  return out;
}

void addLines(const Figures& f, const std::string& prefix, std::vector<std::string>& out) {
  std::string line;
  for (const auto& [name, value] : f.values) line += (line.empty() ? "" : ", ") + name + " " + text(value);
  if (!line.empty()) out.push_back(prefix + line);
  for (const auto& [name, part] : f.parts) addLines(part, prefix + name + ": ", out);
}

}  // namespace

nlohmann::json Figures::toJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : values) std::visit([&j, &name](const auto& x) { j[name] = x; }, value);
  for (const auto& [name, part] : parts) j[name] = part.toJson();
  return j;
}

std::vector<std::string> Figures::lines() const {
  std::vector<std::string> out;
  addLines(*this, "", out);
  return out;
}

}  // namespace rsec::sparsify
