// Times a fresh distance grid of each built-in's environment filled where
// 400,000 uniform points ask it (nearly all of its blocks), and prints a
// hash of the bounds those points get, to compare two revisions' fills.
// fill.log has one revision's fill against another: its distance_grid.cpp
// (in SRC, with its header under SRC/rsec/core/world/detail) compiled
// beside this file and linked with a build tree B's other libraries:
//   g++ -O3 -DNDEBUG -std=c++20 -ISRC -Icore/include -Iio/include -isystem /usr/include/eigen3 \
//     grid_fill.cpp SRC/distance_grid.cpp B/io/librsec_io.a B/core/librsec_core.a -lassimp \
//     -lurdfdom_model -ltinyxml -lyaml-cpp -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5 -lfcl -lccd
#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <random>

#include "rsec/core/world/detail/distance_grid.h"
#include "rsec/io/scenario_file.h"

int main() {
  using namespace rsec;
  for (const char* name : {"easy", "cubicles", "bugtrap", "alpha"}) {
    const ScenarioFile f = parseScenarioFile(resolveScenarioPath(name));
    const ScenarioMeshes meshes = loadScenarioMeshes(f);
    double radius = 0;
    for (const auto& v : meshes.robot.vertices) radius = std::max(radius, v.norm());
    // The world's grid: 0.15 R apart, reach 3 R, over the bounds and a margin.
    Eigen::AlignedBox3d region(f.volume.min, f.volume.max);
    const double spacing = std::max(0.15 * radius, std::cbrt(region.volume() / (1 << 25)));
    region.min().array() -= radius + spacing;
    region.max().array() += radius + spacing;
    const auto start = std::chrono::steady_clock::now();
    const detail::DistanceGrid grid(meshes.world, region, spacing, 3 * radius);
    std::mt19937_64 rng(1);
    std::uint64_t hash = 1469598103934665603u;
    for (int i = 0; i < 400000; ++i) {
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) p[k] = std::uniform_real_distribution<double>(region.min()[k], region.max()[k])(rng);
      hash = (hash ^ std::bit_cast<std::uint64_t>(grid.lowerBound(p))) * 1099511628211u;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-8s hash %016llx  %.3f s\n", name, static_cast<unsigned long long>(hash), seconds);
  }
}
