#pragma once
// What a reader tolerates but a user should hear of (an SRDF pair naming a
// link the URDF lacks, a mobile base held still): one line on stderr.
#include <string>

namespace rsec {

void warn(const std::string& message);

}  // namespace rsec
