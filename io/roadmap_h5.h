#pragma once
// Roadmaps in HDF5, schema in docs/FORMAT.md. Writes are atomic; reads check
// the format, the shapes and types of every dataset and every index range, so
// a corrupt or foreign file is an InputError, never a crash.
#include <cstdint>
#include <string>

#include "roadmap.h"

namespace rsec {

struct RoadmapInfo {
  std::string scenario;             // scenario name
  std::uint64_t scenario_hash = 0;  // of the .cfg and its meshes
  std::string generator;            // "prm_star", "rsec", "spanner", "greedy_spanner"
  std::string parameters = "{}";    // JSON text of the settings that made it
  std::uint64_t seed = 0;
  std::string rsec_version = RSEC_VERSION;
};

struct StoredRoadmap {
  Roadmap roadmap;
  RoadmapInfo info;
};

inline constexpr const char* kRoadmapFormat = "rsec-roadmap";
inline constexpr int kRoadmapFormatVersion = 1;

// Compacts the ids; writes to a temporary file and renames it into place.
void saveRoadmap(const std::string& path, const Roadmap& g, const RoadmapInfo& info);
StoredRoadmap loadRoadmap(const std::string& path);

}  // namespace rsec
