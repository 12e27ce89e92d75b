#pragma once
// The two ways a command fails on its files. Bad input from a user's file
// names the file and the field (exit code 2); a file that cannot be written
// (disk full, a device error) is an output error (exit code 1).
#include <stdexcept>
#include <string>

namespace rsec {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& what)
      : std::runtime_error(file + ": " + (field.empty() ? "" : field + ": ") + what) {}
};

class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& file, const std::string& reason)
      : std::runtime_error("cannot write " + file + ": " + reason) {}
};

}  // namespace rsec
