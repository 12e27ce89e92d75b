// The built-in methods, one line each, in the help's and the batch's order.
#include "rsec/sparsify/registry.h"

#include "methods.h"
#include "rsec/core/base/settings_error.h"

namespace rsec::sparsify {

namespace {

std::deque<Method>& registry() {
  static std::deque<Method> all{
      rsecMethod(),
      spannerMethod(),
      hybridMethod(),
      relaxedMethod(),
      greedySpannerMethod(),
      spars2Method(),
  };
  return all;
}

}  // namespace

const std::deque<Method>& methods() { return registry(); }

const Method& methodNamed(const std::string& name) {
  for (const Method& m : methods())
    if (m.name() == name) return m;
  std::string list;
  for (const auto& n : methodNames()) list += (list.empty() ? "" : ", ") + n;
  throw SettingsError("method: unknown '" + name + "' (one of " + list + ")");
}

std::vector<std::string> methodNames() {
  std::vector<std::string> out;
  for (const Method& m : methods()) out.push_back(m.name());
  return out;
}

void registerMethod(Method method) {
  for (const Method& m : methods())
    if (m.name() == method.name()) throw SettingsError("method: '" + method.name() + "' is registered already");
  registry().push_back(std::move(method));
}

}  // namespace rsec::sparsify
