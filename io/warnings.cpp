#include "rsec/io/warnings.h"

#include <cstdio>

namespace rsec {

void warn(const std::string& message) { std::fprintf(stderr, "rsec: warning: %s\n", message.c_str()); }

}  // namespace rsec
