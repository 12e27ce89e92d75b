#pragma once
// A sparsification method's declared parameter, as OMPL's planners declare
// theirs: a field of the method's settings struct S with a name, a type, the
// values it accepts (a range or a list of names), a help text; its default
// is the field's in the method's default settings. The name is the JSON key
// its value is recorded under and, with '-' for '_', the command-line option
// (--sparse-delta); text and JSON convert through the field's type, so every
// method parses, prints and records its settings the same way. Where a name
// means another thing for another method or command (k: PRM*'s neighbours;
// seed: the contraction points'), the option is spelt otherwise
// (--spanner-k, --spanner-seed), the same as the batch's sweep of it.
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "rsec/core/world/certificates.h"
#include "rsec/core/contraction/rsec_settings.h"
#include "rsec/core/base/settings_error.h"

namespace rsec::sparsify {

// The values a numeric parameter accepts, as its help shows them and its
// setter checks them: "(0, 1]", ">= 1", "> 0".
struct Range {
  std::optional<double> low, high;
  bool low_open = false, high_open = false;

  static Range atLeast(double x) { return {x, std::nullopt, false, false}; }
  static Range above(double x) { return {x, std::nullopt, true, false}; }
  static Range between(double lo, double hi, bool lo_open, bool hi_open) { return {lo, hi, lo_open, hi_open}; }
  bool bounded() const { return low || high; }
  bool holds(double x) const;
  std::string text() const;  // "" when unbounded
};

template <typename S>
struct ParamOf {
  std::string name;
  std::string help;
  std::vector<std::string> choices;  // the names a choice accepts (empty: a number)
  std::string type_name;             // as --help shows the value: FLOAT, UINT or NAME
  // False for a setting that cannot change the roadmap (certificates, the
  // speculation window): the output does not record it.
  bool recorded = true;
  std::function<void(S&, const std::string&)> set;            // SettingsError naming the param
  std::function<std::optional<nlohmann::json>(const S&)> get;  // nothing: an optional not set
  std::function<void(S&, const nlohmann::json&)> read;         // SettingsError when of the wrong type
  std::function<bool(const S&)> recorded_when = [](const S&) { return true; };
  std::string short_option;  // e.g. "-d" besides --drift (empty: none)
  std::string option;        // the command line's spelling, when not the name's (--spanner-k for the spanner's k)
  Range range;               // the values a number accepts (unbounded: any)

  ParamOf&& recordedWhen(std::function<bool(const S&)> when) && {
    recorded_when = std::move(when);
    return std::move(*this);
  }
  ParamOf&& shortOption(std::string option) && {
    short_option = std::move(option);
    return std::move(*this);
  }
  ParamOf&& spelledOnTheCommandLine(std::string spelling) && {
    option = std::move(spelling);
    return std::move(*this);
  }
  ParamOf&& within(Range r) && {
    range = r;
    return std::move(*this);
  }
};

namespace detail {

// Text and JSON of each field type.
template <typename T>
struct Value;

template <>
struct Value<double> {
  static double parse(const std::string& s, const std::string& name) {
    double x = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(x))
      throw SettingsError(name + ": not a number: '" + s + "'");
    return x;
  }
  static nlohmann::json json(double x) { return x; }
  static double read(const nlohmann::json& j, const std::string& name) {
    if (!j.is_number()) throw SettingsError(name + ": not a number");
    return j.get<double>();
  }
};

template <typename T>
  requires std::is_unsigned_v<T>
struct Value<T> {
  static T parse(const std::string& s, const std::string& name) {
    T x = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (s.empty() || ec != std::errc{} || end != s.data() + s.size())
      throw SettingsError(name + ": not a whole number from 0 to " + std::to_string(std::numeric_limits<T>::max()) +
                          ": '" + s + "'");
    return x;
  }
  static nlohmann::json json(T x) { return x; }
  static T read(const nlohmann::json& j, const std::string& name) {
    if (!j.is_number_unsigned() || j.get<std::uint64_t>() > std::numeric_limits<T>::max())
      throw SettingsError(name + ": not a whole number");
    return j.get<T>();
  }
};

// An enum with a name table: toString(E), a parser and the names.
template <typename E, auto Parse, auto Names>
struct NamedValue {
  static E parse(const std::string& s, const std::string&) { return Parse(s); }
  static nlohmann::json json(E x) { return toString(x); }
  static E read(const nlohmann::json& j, const std::string& name) {
    if (!j.is_string()) throw SettingsError(name + ": not a name");
    return Parse(j.get<std::string>());
  }
  static std::vector<std::string> names() { return Names(); }
};
template <>
struct Value<EdgeOrder> : NamedValue<EdgeOrder, parseEdgeOrder, edgeOrderNames> {};
template <>
struct Value<ContractionPoint> : NamedValue<ContractionPoint, parseContractionPoint, contractionPointNames> {};
template <>
struct Value<Reinsertion> : NamedValue<Reinsertion, parseReinsertion, reinsertionNames> {
  // Files of rsec before the changed rule record the rule as on (true) or off.
  static Reinsertion read(const nlohmann::json& j, const std::string& name) {
    if (j.is_boolean()) return j.get<bool>() ? Reinsertion::Paper : Reinsertion::Off;
    return NamedValue::read(j, name);
  }
};
template <>
struct Value<CertificateMode> : NamedValue<CertificateMode, parseCertificateMode, certificateModeNames> {};

template <typename T>
concept Named = requires { Value<T>::names(); };

template <typename T>
struct Unwrapped {
  using Type = T;
};
template <typename T>
struct Unwrapped<std::optional<T>> {
  using Type = T;
};

template <typename M>
struct MemberOf;
template <typename C, typename T>
struct MemberOf<T C::*> {
  using Class = C;
  using Type = T;
};

}  // namespace detail

// The parameter `name` over the field S::*Member (S, or a base of it). An
// optional field is recorded only when set.
template <typename S, auto Member>
ParamOf<S> param(std::string name, std::string help, bool recorded = true) {
  using Stored = typename detail::MemberOf<decltype(Member)>::Type;
  using T = typename detail::Unwrapped<Stored>::Type;
  using V = detail::Value<T>;
  ParamOf<S> p;
  p.name = name, p.help = std::move(help), p.recorded = recorded;
  if constexpr (detail::Named<T>) p.choices = V::names();
  p.type_name = detail::Named<T> ? "NAME" : std::is_floating_point_v<T> ? "FLOAT" : "UINT";
  p.set = [name](S& s, const std::string& text) { s.*Member = V::parse(text, name); };
  p.get = [](const S& s) -> std::optional<nlohmann::json> {
    const Stored& value = s.*Member;
    if constexpr (std::is_same_v<Stored, T>) return V::json(value);
    else return value ? std::optional(V::json(*value)) : std::nullopt;
  };
  p.read = [name](S& s, const nlohmann::json& j) { s.*Member = V::read(j, name); };
  return p;
}

}  // namespace rsec::sparsify
