#include "rsec/io/read_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rsec/io/errors.h"

namespace rsec {

std::string readFile(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(path)) throw InputError(path, "", fs::exists(path) ? "not a regular file" : "file not found");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace rsec
