#include "rsec/core/contraction/rsec_settings.h"

#include <cmath>
#include <stdexcept>

#include "rsec/core/base/enum_names.h"
#include "rsec/core/base/settings_error.h"

namespace rsec {

namespace {


constexpr NameTable<Reinsertion, 3> kReinsertions{
    {{Reinsertion::Paper, "paper"}, {Reinsertion::Changed, "changed"}, {Reinsertion::Off, "off"}}};

}  // namespace

void RsecSettings::validate() const {
  if (!(drift > 0.0 && drift <= 1.0))
    throw SettingsError("drift: must lie in (0, 1], a share of the diagonal (the paper's tables: 0.01 to 0.16)");
  if (target_compression && !(*target_compression >= 1.0))
    throw SettingsError("target_compression: must be at least 1");
  if (max_seconds && !(*max_seconds > 0.0)) throw SettingsError("max_seconds: must be positive");
  if (!(relax_stretch >= 1.0) || !std::isfinite(relax_stretch))
    throw SettingsError("relax_stretch: must be a number of at least 1");
  if (max_stretch && (!(*max_stretch >= 1.0) || !std::isfinite(*max_stretch)))
    throw SettingsError("max_stretch: must be a number of at least 1");
  if (window && *window == 0) throw SettingsError("window: must be at least 1");
}

void RelaxedSettings::validate() const {
  RsecSettings::validate();
  if (relax == 0) throw SettingsError("relax: the relaxed method needs at least 1");
}

std::string toString(Reinsertion r) { return nameOf(kReinsertions, r); }
Reinsertion parseReinsertion(const std::string& s) { return parseName(kReinsertions, s, "reinsert"); }

std::vector<std::string> reinsertionNames() { return namesOf(kReinsertions); }

}  // namespace rsec
