#pragma once
// `--help` as a terminal shows it: every description wrapped at 100
// columns beside the option or subcommand it explains.
#include <CLI/CLI.hpp>

namespace rsec::app {

class WrappingFormatter : public CLI::Formatter {
 public:
  static constexpr std::size_t kWidth = 100;
  WrappingFormatter() { column_width(30); }
  std::string make_option(const CLI::Option* opt, bool is_positional) const override;
  std::string make_subcommand(const CLI::App* sub) const override;
  std::string make_description(const CLI::App* app) const override;
};

// `text` broken at spaces into lines of at most `width` characters (a word
// longer than that stands alone), each after `indent` spaces but the first.
std::string wrapText(const std::string& text, std::size_t width, std::size_t indent);

}  // namespace rsec::app
