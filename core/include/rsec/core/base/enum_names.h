#pragma once
// One table per enum (value <-> name) serves printing, parsing and the CLI's
// choices.
#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rsec/core/base/settings_error.h"

namespace rsec {

template <typename E, std::size_t N>
using NameTable = std::array<std::pair<E, const char*>, N>;

template <typename E, std::size_t N>
std::string nameOf(const NameTable<E, N>& table, E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return "?";
}

// Throws SettingsError naming the field and listing the accepted names.
template <typename E, std::size_t N>
E parseName(const NameTable<E, N>& table, const std::string& s, const char* field) {
  std::string names;
  for (const auto& [v, name] : table) {
    if (s == name) return v;
    names += names.empty() ? name : std::string(", ") + name;
  }
  throw SettingsError(std::string(field) + ": unknown '" + s + "' (one of " + names + ")");
}

template <typename E, std::size_t N>
std::vector<std::string> namesOf(const NameTable<E, N>& table) {
  std::vector<std::string> out;
  for (const auto& [v, name] : table) out.push_back(name);
  return out;
}

}  // namespace rsec
