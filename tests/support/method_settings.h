#pragma once
// A registered method's settings from parameter texts, as the command line gives them.
#include <map>
#include <string>

#include "rsec/core/base/settings_error.h"
#include "rsec/sparsify/registry.h"

namespace rsec::test {

// `method` with `params` (name -> text) over its defaults.
inline sparsify::Settings settingsOf(const std::string& method, const std::map<std::string, std::string>& params) {
  const sparsify::Method& m = sparsify::methodNamed(method);
  sparsify::Settings s = m.defaults();
  for (const auto& [name, text] : params) m.set(s, name, text);
  return s;
}

// What the method says of one parameter's text: its SettingsError, or "accepted".
inline std::string refusal(const std::string& method, const std::string& param, const std::string& text) {
  try {
    settingsOf(method, {{param, text}});
  } catch (const SettingsError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace rsec::test
