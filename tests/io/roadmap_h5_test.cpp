// HDF5 storage: exact round trips, atomic writes, and corrupt files refused.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>

#include "input_error.h"
#include "roadmap_h5.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;

Roadmap sample() {
  Roadmap g;
  for (int i = 0; i < 6; ++i) {
    State s = at(i, i % 2, 0.5 * i);
    s.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    g.addVertex(s);
  }
  for (auto [a, b] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {0, 5}, {1, 4}}) g.addEdge(a, b);
  g.contract(1, 2, g.state(1));
  return g;
}

const RoadmapInfo kInfo{"cubicles", 123456789, "rsec", R"({"drift":0.4})", 7, RSEC_VERSION};

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(RoadmapH5, RoundTripIsExact) {
  test::TempDir dir;
  const Roadmap g = sample();
  saveRoadmap(dir.file("a.h5"), g, kInfo);
  const StoredRoadmap loaded = loadRoadmap(dir.file("a.h5"));
  EXPECT_EQ(loaded.info.scenario, "cubicles");
  EXPECT_EQ(loaded.info.scenario_hash, 123456789u);
  EXPECT_EQ(loaded.info.parameters, R"({"drift":0.4})");
  EXPECT_EQ(loaded.info.seed, 7u);
  const Roadmap c = g.compacted();
  ASSERT_EQ(loaded.roadmap.vertexCount(), c.vertexCount());
  ASSERT_EQ(loaded.roadmap.edgeCount(), c.edgeCount());
  for (VertexId v = 0; v < c.idBound(); ++v) {
    EXPECT_EQ(loaded.roadmap.state(v).t, c.state(v).t);
    EXPECT_EQ(loaded.roadmap.state(v).q.coeffs(), c.state(v).q.coeffs());
    EXPECT_TRUE(std::ranges::equal(loaded.roadmap.ancestors(v), c.ancestors(v)));
  }
  EXPECT_EQ(loaded.roadmap.originalCount(), 6u);
  saveRoadmap(dir.file("b.h5"), loaded.roadmap, loaded.info);
  EXPECT_EQ(bytes(dir.file("a.h5")), bytes(dir.file("b.h5")));
}

TEST(RoadmapH5, LargeRoadmapsAreChunkedAndCompressed) {
  test::TempDir dir;
  Roadmap g;
  for (int i = 0; i < 10000; ++i) g.addVertex(at(i % 100, i / 100, 0));
  for (VertexId i = 0; i + 1 < 10000; ++i) g.addEdge(i, i + 1);
  saveRoadmap(dir.file("big.h5"), g, kInfo);
  EXPECT_LT(std::filesystem::file_size(dir.file("big.h5")), 10000u * 7 * 8);
  EXPECT_EQ(loadRoadmap(dir.file("big.h5")).roadmap.edgeCount(), 9999u);
}

TEST(RoadmapH5, WritesLeaveNoTemporaryFiles) {
  test::TempDir dir;
  saveRoadmap(dir.file("a.h5"), sample(), kInfo);
  EXPECT_THROW(saveRoadmap(dir.file("missing-dir/a.h5"), sample(), kInfo), InputError);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.file(""))) ++files;
  EXPECT_EQ(files, 1u);
}

std::string loadError(const std::string& path) {
  return test::inputErrorOf([&] { loadRoadmap(path); });
}

TEST(RoadmapH5, TruncatedGarbageAndForeignFilesAreRefused) {
  test::TempDir dir;
  saveRoadmap(dir.file("a.h5"), sample(), kInfo);
  const std::string good = bytes(dir.file("a.h5"));
  dir.write("half.h5", good.substr(0, good.size() / 2));
  EXPECT_NE(loadError(dir.file("half.h5")).find("half.h5"), std::string::npos);
  dir.write("junk.h5", "definitely not hdf5");
  EXPECT_NE(loadError(dir.file("junk.h5")).find("not an HDF5 file"), std::string::npos);
  EXPECT_NE(loadError(dir.file("none.h5")).find("file not found"), std::string::npos);
  const hid_t f = H5Fcreate(dir.file("foreign.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(f);
  EXPECT_NE(loadError(dir.file("foreign.h5")).find("attribute format: missing"), std::string::npos);
}

TEST(RoadmapH5, OutOfRangeEdgesAndWrongShapesAreRefused) {
  test::TempDir dir;
  saveRoadmap(dir.file("a.h5"), sample(), kInfo);
  {
    const hid_t f = H5Fopen(dir.file("a.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, "edges", H5P_DEFAULT);
    std::vector<std::uint32_t> edges(2 * 6, 99);
    H5Dwrite(d, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, edges.data());
    H5Dclose(d);
    H5Fclose(f);
  }
  EXPECT_NE(loadError(dir.file("a.h5")).find("dataset edges: endpoint out of range"), std::string::npos);
  saveRoadmap(dir.file("b.h5"), sample(), kInfo);
  {
    const hid_t f = H5Fopen(dir.file("b.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "weights", H5P_DEFAULT);
    const hsize_t dims[2] = {6, 2};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t d = H5Dcreate2(f, "weights", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(d);
    H5Sclose(space);
    H5Fclose(f);
  }
  EXPECT_NE(loadError(dir.file("b.h5")).find("dataset weights: wrong shape"), std::string::npos);
}

}  // namespace
}  // namespace rsec
