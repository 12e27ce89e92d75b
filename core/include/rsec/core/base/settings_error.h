#pragma once
// A setting outside its range, named by its field. Bad input when the user
// gave it (the command line maps it to exit code 2); a plain
// std::invalid_argument stays an internal precondition (exit code 1).
#include <stdexcept>

namespace rsec {

class SettingsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace rsec
