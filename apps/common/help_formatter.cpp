#include "common/help_formatter.h"

#include <sstream>

namespace rsec::app {

std::string wrapText(const std::string& text, std::size_t width, std::size_t indent) {
  std::string out, line;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

namespace {

// "  name" in the left column, the description wrapped in the right one
// (below the name when the name fills the column), 2 columns short of the
// width: CLI11 indents an option group's options by 2.
std::string twoColumns(const std::string& name, const std::string& description, std::size_t column) {
  constexpr std::size_t kGroupIndent = 2;
  std::string out = "  " + name;
  if (description.empty()) return out + "\n";
  out += out.size() < column ? std::string(column - out.size(), ' ') : "\n" + std::string(column, ' ');
  return out + wrapText(description, WrappingFormatter::kWidth - kGroupIndent - column, column) + "\n";
}

}  // namespace

std::string WrappingFormatter::make_option(const CLI::Option* opt, bool is_positional) const {
  return twoColumns(make_option_name(opt, is_positional) + make_option_opts(opt), make_option_desc(opt),
                    get_column_width());
}

std::string WrappingFormatter::make_subcommand(const CLI::App* sub) const {
  return twoColumns(sub->get_display_name(), sub->get_description(), get_column_width());
}

std::string WrappingFormatter::make_description(const CLI::App* app) const {
  std::string out;
  std::istringstream lines(CLI::Formatter::make_description(app));
  for (std::string line; std::getline(lines, line);) out += wrapText(line, kWidth, 0) + "\n";
  return out;
}

}  // namespace rsec::app
