#pragma once
// Roadmaps in HDF5, schema in docs/FORMAT.md. Writes are atomic; reads check
// the format, the shapes and types of every dataset and every index range, so
// a corrupt or foreign file is an InputError, never a crash.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "rsec/core/graph/roadmap.h"

namespace rsec {

// The version of rsec that writes a file.
std::string rsecVersion();

struct RoadmapInfo {
  std::string scenario;             // as the user gave it: a built-in name or a .cfg path
  std::uint64_t scenario_hash = 0;  // of the .cfg and its meshes
  std::string generator;            // what made it: prm_star, ompl_prmstar, ompl_import, or a sparsification method's name
  std::string parameters = "{}";    // JSON text of the settings that made it
  std::uint64_t seed = 0;
  std::string rsec_version = rsecVersion();
  std::string scenario_path;        // the .cfg, absolute (empty in files of rsec 0.1.0)
};

template <class G>
struct BasicStoredRoadmap {
  G roadmap;
  RoadmapInfo info;
};
using StoredRoadmap = BasicStoredRoadmap<Roadmap>;
using StoredJointRoadmap = BasicStoredRoadmap<JointRoadmap>;

inline constexpr const char* kRoadmapFormat = "rsec-roadmap";
// The generators besides the sparsification methods (whose names are the
// registry's, apps/methods): `rsec generate`'s PRM* and OMPL's PRMstar, and
// `rsec import`. Their vertices are originals, each its own single ancestor,
// which the reader checks.
inline constexpr std::array<const char*, 3> kOriginalGenerators{"prm_star", "ompl_prmstar", "ompl_import"};
// Every vertex its own single ancestor, and no other original: a roadmap as
// generated or imported, not sparsified from another.
template <class Metric>
bool isOriginalRoadmap(const BasicRoadmap<Metric>& g);
inline constexpr int kRoadmapFormatVersion = 1;

// Compacts the ids; writes to a temporary file and renames it into place.
// A rigid body's roadmap (state_space SE3) or a robot's (R<n>, with its
// joint names).
template <class Metric>
void saveRoadmap(const std::string& path, const BasicRoadmap<Metric>& g, const RoadmapInfo& info);
StoredRoadmap loadRoadmap(const std::string& path);
// A robot's roadmap: its state space and joint names must be `space`'s.
StoredJointRoadmap loadJointRoadmap(const std::string& path, const JointSpace& space);
// A robot's file read without its scenario, as `rsec roadmap info` reads it:
// every dataset checked but the weights, taken as stored (the distance needs
// the joints' limits, which only the scenario knows); its metric is not the
// robot's, so it serves for counting, not for planning.
StoredJointRoadmap loadJointRoadmapAlone(const std::string& path);
// What a file says of itself without its datasets: its info and state space
// (`SE3`, or `R<n>` for a robot), so that a command can find the scenario,
// and so the joint space, a robot's roadmap loads in.
struct RoadmapHeader {
  RoadmapInfo info;
  std::string state_space;
  std::vector<std::string> joint_names;  // a robot's, in the order of its states' values
  bool isRobot() const { return state_space != "SE3"; }
};
RoadmapHeader loadRoadmapHeader(const std::string& path);
// The same from an HDF5 file image in memory (the fuzzer's entry); `name`
// stands for the file in errors.
StoredRoadmap loadRoadmapImage(const std::string& name, std::span<const std::byte> image);

}  // namespace rsec
