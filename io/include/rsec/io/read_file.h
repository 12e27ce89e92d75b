#pragma once
// A whole input file, or an InputError naming it: missing, not a regular
// file, or unreadable.
#include <string>

namespace rsec {

std::string readFile(const std::string& path);

}  // namespace rsec
