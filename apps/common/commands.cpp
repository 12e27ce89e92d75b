#include "common/commands.h"

#include <charconv>
#include <cstdint>
#include <string>

namespace rsec::app {

const CLI::Validator& wholeNumber() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size())
          return "'" + s + "' is not a whole number from 0 to 18446744073709551615";
        return {};
      },
      "");
  return v;
}

void refuseRenamed(CLI::App& cmd, const std::string& old, const std::string& now) {
  cmd.add_option_function<std::string>(old, [old, now](const std::string&) { throw CLI::ValidationError(old, now); })
      ->group("");  // not in --help
}

void refuseRenamedValue(CLI::Option& option, const std::string& old, const std::string& now) {
  option.check(CLI::Validator(
      [old, now](std::string& s) -> std::string { return s == old ? "'" + old + "' is now '" + now + "'" : ""; }, ""));
}

void addOmplPhaseOptions(CLI::App& cmd, OmplPhases& phases) {
  const auto add = [&](const char* name, std::uint64_t& checks, const char* phase) {
    cmd.add_option(name, checks,
                   std::string("With --generator ompl: the collision checks of each ") + phase +
                       " phase. OMPL's solve() changes phase by time and makes 2.5 (easy) to 9.1 (alpha) growth "
                       "checks per expansion check on this machine's built-ins, 4.2 to 14.9 on OMPL.app's meshes; "
                       "the defaults make 3 (docs/OMPL.md)")
        ->check(wholeNumber())
        ->capture_default_str();
  };
  add("--growth-checks", phases.growth_checks, "growth");
  add("--expansion-checks", phases.expansion_checks, "expansion");
}

void addCertificatesOption(CLI::App& cmd, CertificateMode& mode) {
  cmd.add_option_function<std::string>(
         "--certificates", [&mode](const std::string& s) { mode = parseCertificateMode(s); },
                 "Safety certificates: skip motion states that a known clearance proves valid (the same answers, "
                 "fewer collision checks). auto: on where a distance query is cheap enough on this scenario")
      ->check(CLI::IsMember(certificateModeNames()))
      ->default_str(toString(mode));
}

}  // namespace rsec::app
