// Writes the records (fuzz_inputs.h) of each roadmap file given, as the
// roadmap fuzz target's seeds: make_roadmap_seeds OUT_DIR FILE.h5...
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fuzz_inputs.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: make_roadmap_seeds OUT_DIR FILE.h5...\n");
    return 2;
  }
  for (int i = 2; i < argc; ++i) {
    const auto out = std::filesystem::path(argv[1]) / std::filesystem::path(argv[i]).stem().concat(".records");
    std::ofstream(out, std::ios::binary) << rsec::fuzz::recordsOfRoadmapFile(argv[i]);
  }
  return 0;
}
