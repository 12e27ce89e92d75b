#pragma once
// Bad input from a user's file: the message names the file and the field.
// The command line maps it to exit code 2.
#include <stdexcept>
#include <string>

namespace rsec {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& what)
      : std::runtime_error(file + ": " + (field.empty() ? "" : field + ": ") + what) {}
};

}  // namespace rsec
