// HDF5 storage: exact round trips, atomic writes, and corrupt files refused.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <span>

#include "files.h"
#include "roadmaps.h"
#include "rsec/io/errors.h"
#include "rsec/io/roadmap_h5.h"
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

const RoadmapInfo kInfo{"cubicles", 123456789, "rsec", R"({"drift":0.4})", 7, rsecVersion(), "/data/cubicles.cfg"};

// Saved and loaded back: the compacted roadmap bit for bit, and the same
// bytes when saved again. Returns what was loaded of the info.
template <class G, class Load>
RoadmapInfo expectExactRoundTrip(const G& g, Load&& load) {
  test::TempDir dir;
  saveRoadmap(dir.file("a.h5"), g, kInfo);
  const auto loaded = load(dir.file("a.h5"));
  test::expectIdentical(g.compacted(), loaded.roadmap);
  EXPECT_EQ(loaded.roadmap.originalCount(), g.originalCount());
  saveRoadmap(dir.file("b.h5"), loaded.roadmap, loaded.info);
  EXPECT_EQ(test::readText(dir.file("a.h5")), test::readText(dir.file("b.h5")));
  return loaded.info;
}

TEST(RoadmapH5, RoundTripIsExact) {
  const RoadmapInfo info = expectExactRoundTrip(sample(), [](const std::string& f) { return loadRoadmap(f); });
  EXPECT_EQ(info.scenario, "cubicles");
  EXPECT_EQ(info.scenario_hash, 123456789u);
  EXPECT_EQ(info.parameters, R"({"drift":0.4})");
  EXPECT_EQ(info.seed, 7u);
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
  const std::string good = test::readText(dir.file("a.h5"));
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
  EXPECT_NE(loadError(dir.file("a.h5")).find("dataset edges: row 0: endpoint out of range"), std::string::npos)
      << loadError(dir.file("a.h5"));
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

// Replaces a dataset of a saved roadmap by `data` (rows of `cols`), as a
// hostile or broken writer would leave it.
template <typename T>
void replaceDataset(const std::string& file, const char* name, hid_t type, const std::vector<T>& data, hsize_t cols) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, name, H5P_DEFAULT);
  const hsize_t dims[2] = {data.size() / cols, cols};
  const hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
  const hid_t d = H5Dcreate2(f, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(d);
  H5Sclose(space);
  H5Fclose(f);
}

template <typename T>
std::vector<T> readDataset(const std::string& file, const char* name, hid_t type) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<T> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

// Saves the sample, lets `corrupt` change one dataset, and returns the load error.
template <typename T>
std::string errorAfter(const char* name, hid_t type, hsize_t cols, const std::function<void(std::vector<T>&)>& corrupt,
                       const RoadmapInfo& info = kInfo) {
  test::TempDir dir;
  const std::string file = dir.file("a.h5");
  saveRoadmap(file, sample(), info);
  auto data = readDataset<T>(file, name, type);
  corrupt(data);
  replaceDataset(file, name, type, data, cols);
  return loadError(file);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(RoadmapH5, OffsetsAreCheckedBeforeAnySlicing) {
  // Found by mutation: one large offset, then a smaller one (a crash before).
  const auto e = errorAfter<std::uint64_t>("provenance/offsets", H5T_NATIVE_UINT64, 1,
                                           [](auto& o) { o[1] = 1'000'000'000; });
  EXPECT_NE(e.find("dataset provenance/offsets: decreases at row 2"), std::string::npos) << e;
  const auto last = errorAfter<std::uint64_t>("provenance/offsets", H5T_NATIVE_UINT64, 1, [](auto& o) { o.back() += 9; });
  EXPECT_NE(last.find("dataset provenance/offsets"), std::string::npos) << last;
}

TEST(RoadmapH5, WeightsMustBeTheDistancesOfTheirEndpoints) {
  for (double bad : {-5.0, kNaN, std::numeric_limits<double>::infinity(), 1e3}) {
    const auto e = errorAfter<double>("weights", H5T_NATIVE_DOUBLE, 1, [&](auto& w) { w[0] = bad; });
    EXPECT_NE(e.find("dataset weights: row 0: weight"), std::string::npos) << bad << ": " << e;
  }
}

TEST(RoadmapH5, NonFiniteOrNonUnitStatesAreRefused) {
  const auto state = errorAfter<double>("states", H5T_NATIVE_DOUBLE, 7, [](auto& s) { s[7 + 2] = kNaN; });
  EXPECT_NE(state.find("dataset states: row 1 is not finite"), std::string::npos) << state;
  const auto original =
      errorAfter<double>("provenance/original_states", H5T_NATIVE_DOUBLE, 7, [](auto& s) { s[0] = kNaN; });
  EXPECT_NE(original.find("dataset provenance/original_states: row 0 is not finite"), std::string::npos) << original;
  const auto rotation = errorAfter<double>("states", H5T_NATIVE_DOUBLE, 7, [](auto& s) { s[6] *= 2; });
  EXPECT_NE(rotation.find("quaternion not of unit norm"), std::string::npos) << rotation;
}

TEST(RoadmapH5, EdgesMustBeSortedPairsWithTheSmallerEndFirst) {
  const auto flipped = errorAfter<std::uint32_t>("edges", H5T_NATIVE_UINT32, 2, [](auto& e) { std::swap(e[0], e[1]); });
  EXPECT_NE(flipped.find("dataset edges: row 0: rows must be (u, v) with u < v"), std::string::npos) << flipped;
  const auto repeated = errorAfter<std::uint32_t>("edges", H5T_NATIVE_UINT32, 2, [](auto& e) {
    e[2] = e[0];
    e[3] = e[1];
  });
  EXPECT_NE(repeated.find("row 1: rows must be (u, v) with u < v, sorted and distinct"), std::string::npos) << repeated;
}

TEST(RoadmapH5, AncestorsMustPartitionTheOriginalsInOrder) {
  // The sample's last vertex is the contraction, with ancestors {1, 2}.
  const auto unsorted =
      errorAfter<std::uint32_t>("provenance/ancestors", H5T_NATIVE_UINT32, 1, [](auto& a) { std::swap(a[4], a[5]); });
  EXPECT_NE(unsorted.find("dataset provenance/ancestors: vertex 4"), std::string::npos) << unsorted;
  const auto repeated =
      errorAfter<std::uint32_t>("provenance/ancestors", H5T_NATIVE_UINT32, 1, [](auto& a) { a[4] = a[0]; });
  EXPECT_NE(repeated.find("vertex 4"), std::string::npos) << repeated;
}

// A generator is a name (a method of a later rsec reads as well); prm_star
// and ompl_import promise original vertices.
TEST(RoadmapH5, TheGeneratorMustBeANameAndFitTheProvenance) {
  test::TempDir dir;
  RoadmapInfo info = kInfo;
  info.generator = "Magic!";
  saveRoadmap(dir.file("magic.h5"), sample(), info);
  EXPECT_NE(loadError(dir.file("magic.h5")).find("attribute generator: 'Magic!' is not a generator's name"),
            std::string::npos);
  info.generator = "a_later_method";
  saveRoadmap(dir.file("later.h5"), sample(), info);
  EXPECT_EQ(loadRoadmap(dir.file("later.h5")).info.generator, "a_later_method");
  info.generator = "prm_star";  // an RSEC result relabelled
  saveRoadmap(dir.file("relabelled.h5"), sample(), info);
  EXPECT_NE(loadError(dir.file("relabelled.h5")).find("attribute generator: prm_star"), std::string::npos);
}

TEST(RoadmapH5, ACorruptSizeIsRefusedBeforeAllocating) {
  test::TempDir dir;
  const std::string file = dir.file("a.h5");
  saveRoadmap(file, sample(), kInfo);
  {  // 2^40 rows claimed, nothing stored: a chunked dataset never written
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "states", H5P_DEFAULT);
    const hsize_t dims[2] = {hsize_t{1} << 40, 7}, chunk[2] = {1024, 7};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(props, 2, chunk);
    H5Dclose(H5Dcreate2(f, "states", H5T_IEEE_F64LE, space, H5P_DEFAULT, props, H5P_DEFAULT));
    H5Pclose(props);
    H5Sclose(space);
    H5Fclose(f);
  }
  EXPECT_NE(loadError(file).find("dataset states: 1099511627776 rows, more than the file holds"), std::string::npos)
      << loadError(file);
}

TEST(RoadmapH5, AnImageInMemoryReadsAsItsFile) {
  test::TempDir dir;
  saveRoadmap(dir.file("a.h5"), sample(), kInfo);
  const std::string image = test::readText(dir.file("a.h5"));
  const auto loaded = loadRoadmapImage("a.h5", std::as_bytes(std::span(image)));
  EXPECT_EQ(loaded.roadmap.edgeCount(), loadRoadmap(dir.file("a.h5")).roadmap.edgeCount());
  const std::string half = image.substr(0, image.size() / 2);
  EXPECT_THROW(loadRoadmapImage("half.h5", std::as_bytes(std::span(half))), InputError);
}

// A robot's roadmap: its joint space's name and joint names stored, and
// checked against the scenario's on loading.
const JointSpace kArm({{-1, 1, false, 1.0, "shoulder"}, {-2, 2, false, 1.0, "elbow"}, {0, 0, true, 1.0, "wrist"}});

JointRoadmap jointSample() {
  JointRoadmap g(kArm);
  for (int i = 0; i < 5; ++i) g.addVertex(Eigen::Vector3d(0.1 * i, -0.3 * i, 3.0 - 0.7 * i));
  for (auto [a, b] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 4}, {0, 4}}) g.addEdge(a, b);
  g.contract(1, 2, kArm.interpolate(g.state(1), g.state(2), 0.5));
  return g;
}

std::string jointLoadError(const std::string& path, const JointSpace& space) {
  return test::inputErrorOf([&] { loadJointRoadmap(path, space); });
}

TEST(RoadmapH5, AJointRoadmapRoundTripsExactly) {
  expectExactRoundTrip(jointSample(), [](const std::string& f) { return loadJointRoadmap(f, kArm); });
}

TEST(RoadmapH5, AJointRoadmapLoadsOnlyForItsOwnJoints) {
  test::TempDir dir;
  saveRoadmap(dir.file("arm.h5"), jointSample(), kInfo);
  saveRoadmap(dir.file("body.h5"), sample(), kInfo);
  const auto as_body = loadError(dir.file("arm.h5"));
  EXPECT_NE(as_body.find("attribute state_space: 'R3', not SE3"), std::string::npos) << as_body;
  const auto as_arm = jointLoadError(dir.file("body.h5"), kArm);
  EXPECT_NE(as_arm.find("attribute state_space: 'SE3', but the scenario's robot has 3 joints (R3)"),
            std::string::npos)
      << as_arm;
  const JointSpace two({{-1, 1, false, 1.0, "shoulder"}, {-2, 2, false, 1.0, "elbow"}});
  EXPECT_NE(jointLoadError(dir.file("arm.h5"), two).find("robot has 2 joints (R2)"), std::string::npos);
  const JointSpace renamed({{-1, 1, false, 1.0, "shoulder"}, {-2, 2, false, 1.0, "knee"}, {0, 0, true, 1.0, "wrist"}});
  const auto names = jointLoadError(dir.file("arm.h5"), renamed);
  EXPECT_NE(names.find("attribute joint_names: 'shoulder elbow wrist', but the scenario's joints are 'shoulder knee wrist'"),
            std::string::npos)
      << names;
}

TEST(RoadmapH5, AJointRoadmapsWeightsAreItsJointDistances) {
  test::TempDir dir;
  const std::string file = dir.file("arm.h5");
  saveRoadmap(file, jointSample(), kInfo);
  auto weights = readDataset<double>(file, "weights", H5T_NATIVE_DOUBLE);
  weights[0] *= 1.5;
  replaceDataset(file, "weights", H5T_NATIVE_DOUBLE, weights, 1);
  EXPECT_NE(jointLoadError(file, kArm).find("dataset weights: row 0: weight"), std::string::npos);
}

}  // namespace
}  // namespace rsec
