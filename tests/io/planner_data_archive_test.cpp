// The strict parser of OMPL's PlannerDataStorage archives: it reads what
// OMPL writes exactly as OMPL's own load does, and refuses every damaged
// variant with an InputError that names the offset, never reading past the
// end or allocating for counts the file cannot hold.
#include <gtest/gtest.h>

#include <cstring>

#include "files.h"
#include "ompl_archives.h"
#include "rsec/io/planner_data_archive.h"
#include "rsec/io/scenario_file.h"

namespace rsec {
namespace {

namespace ob = ompl::base;

ArchiveSpace se3Space(const ob::StateSpace& space) {
  ArchiveSpace out{{}, space.getSerializationLength()};
  space.computeSignature(out.signature);
  return out;
}

struct Fixture {
  Scenario scenario = loadScenario("easy");
  ob::SpaceInformationPtr si = ompl_bridge::omplSpaceFor(scenario);
  ArchiveSpace space = se3Space(*si->getStateSpace());
};

// The archive OMPL's PRMstar writes of `milestones` vertices.
std::string archiveOf(const Fixture& f, unsigned milestones) {
  ob::PlannerData data(f.si);
  test::prmStarData(f.scenario, milestones, data);
  std::ostringstream out;
  ob::PlannerDataStorage().store(data, out);
  return out.str();
}

PlannerDataArchive parse(const std::string& bytes, const ArchiveSpace& space) {
  return parsePlannerDataArchive("a.ompl", std::as_bytes(std::span(bytes)), std::span(&space, 1));
}

// The message of the refusal, or "accepted".
std::string refusal(const std::string& bytes, const ArchiveSpace& space) {
  try {
    parse(bytes, space);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PlannerDataArchive, ReadsWhatOmplWritesAsOmplLoadsIt) {
  const Fixture f;
  ob::PlannerData data(f.si);
  test::prmStarData(f.scenario, 80, data);
  std::ostringstream out;
  ob::PlannerDataStorage().store(data, out);
  const PlannerDataArchive a = parse(out.str(), f.space);

  ob::PlannerData loaded(f.si);
  std::istringstream in(out.str());
  ob::PlannerDataStorage().load(in, loaded);
  ASSERT_EQ(a.vertexCount(), loaded.numVertices());
  ASSERT_EQ(a.edges.size(), loaded.numEdges());
  ASSERT_GT(a.edges.size(), a.vertexCount());
  EXPECT_EQ(a.boost_library_version, 18);  // Debian 12's Boost 1.74
  const auto state = f.si->allocState();
  for (unsigned i = 0; i < loaded.numVertices(); ++i) {
    f.si->getStateSpace()->deserialize(state, a.state(i).data());
    EXPECT_TRUE(f.si->equalStates(state, loaded.getVertex(i).getState())) << i;
    EXPECT_EQ(a.types[i] == PlannerDataArchive::VertexType::Start, loaded.isStartVertex(i));
    EXPECT_EQ(a.types[i] == PlannerDataArchive::VertexType::Goal, loaded.isGoalVertex(i));
  }
  f.si->freeState(state);
  for (const auto& e : a.edges) {
    ob::Cost w;
    ASSERT_TRUE(loaded.getEdgeWeight(e.from, e.to, &w));
    EXPECT_EQ(w.value(), e.weight);
  }
}

TEST(PlannerDataArchive, AnEmptyRoadmapAndEveryCutOfOneAreTold) {
  const Fixture f;
  ob::PlannerData empty(f.si);
  std::ostringstream out;
  ob::PlannerDataStorage().store(empty, out);
  EXPECT_EQ(parse(out.str(), f.space).vertexCount(), 0u);

  const std::string bytes = archiveOf(f, 12);
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    const std::string why = refusal(bytes.substr(0, cut), f.space);
    ASSERT_NE(why.find("a.ompl: offset "), std::string::npos) << cut << ": " << why;
  }
  EXPECT_NE(refusal(bytes + "x", f.space).find("1 bytes after the last edge"), std::string::npos);
}

// Offsets of the fields that the tests write over, in an archive of OMPL's.
struct Layout {
  static constexpr std::size_t kVertexCount = 0x35, kEdgeCount = 0x3d, kSignatureLength = 0x45;
  static constexpr std::size_t kFirstVertex = kSignatureLength + 8 + 7 * 4;  // SE(3)'s signature has 7 ints
  static constexpr std::size_t kFirstStateLength = kFirstVertex + 5 + 2 + 5 + 4 + 4;
};

template <typename T>
std::string with(std::string bytes, std::size_t at, T value) {
  std::memcpy(&bytes[at], &value, sizeof value);
  return bytes;
}

TEST(PlannerDataArchive, CountsAndLengthsBeyondTheFileAreRefusedBeforeAnyAllocation) {
  const Fixture f;
  const std::string bytes = archiveOf(f, 12);
  ASSERT_EQ(parse(bytes, f.space).vertexCount(), 12u);
  for (std::uint64_t huge : {1ULL << 40, ~0ULL, 1000000ULL}) {
    EXPECT_NE(refusal(with(bytes, Layout::kVertexCount, huge), f.space).find("more than the"), std::string::npos);
    EXPECT_NE(refusal(with(bytes, Layout::kEdgeCount, huge), f.space).find("more than the"), std::string::npos);
    EXPECT_NE(refusal(with(bytes, Layout::kSignatureLength, huge), f.space).find("more than the file holds"),
              std::string::npos);
    EXPECT_NE(refusal(with(bytes, Layout::kFirstStateLength, huge), f.space).find("vertex 0: a state of"),
              std::string::npos);
  }
  // Fewer vertices than the file has: what follows is not an edge record.
  EXPECT_NE(refusal(with<std::uint64_t>(bytes, Layout::kVertexCount, 11), f.space).find("edge 0"), std::string::npos);
}

TEST(PlannerDataArchive, OtherSpacesMachinesAndClassesAreNamed) {
  const Fixture f;
  const std::string bytes = archiveOf(f, 5);
  ArchiveSpace se2 = f.space;
  se2.signature[1] = 4;
  EXPECT_NE(refusal(bytes, se2).find("signature differs"), std::string::npos);
  EXPECT_NE(refusal(with<std::uint8_t>(bytes, 0x21, 4), f.space).find("sizeof(long)"), std::string::npos);
  EXPECT_NE(refusal(with<std::int32_t>(bytes, 0x24, 0x01000000), f.space).find("little-endian"), std::string::npos);
  EXPECT_NE(refusal(with<std::uint16_t>(bytes, 0x1e, 5), f.space).find("library version 5"), std::string::npos);
  const std::size_t vertex_class = Layout::kFirstVertex + 5;
  EXPECT_NE(refusal(with<std::int16_t>(bytes, vertex_class, -1), f.space).find("null pointer"), std::string::npos);
  EXPECT_NE(refusal(with<std::int16_t>(bytes, vertex_class, 9), f.space).find("another class"), std::string::npos);
  const std::size_t object_id = vertex_class + 2 + 5;
  EXPECT_NE(refusal(with<std::uint32_t>(bytes, object_id, 3), f.space).find("object id 3, expected 0"), std::string::npos);
  EXPECT_NE(refusal("serialization::archive", f.space).find("not a Boost binary archive"), std::string::npos);
}

TEST(PlannerDataArchive, SeededMutationsAreReadOrRefusedNeverMisread) {
  const Fixture f;
  const std::string archive = archiveOf(f, 40);
  std::mt19937_64 rng(11);
  std::size_t accepted = 0;
  for (int i = 0; i < 2000; ++i) {
    const std::string m = test::mutated(archive, rng);
    try {
      const PlannerDataArchive a = parse(m, f.space);
      ++accepted;
      for (const auto& e : a.edges) ASSERT_TRUE(e.from < a.vertexCount() && e.to < a.vertexCount());
      ASSERT_EQ(a.states.size(), a.vertexCount() * f.space.state_size);
    } catch (const InputError& e) {
      ASSERT_NE(std::string(e.what()).find("a.ompl: offset "), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(accepted, 0u);  // flips inside states and weights leave a readable archive
}

}  // namespace
}  // namespace rsec
