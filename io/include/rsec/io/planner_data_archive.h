#pragma once
// OMPL's PlannerDataStorage file, parsed without OMPL or Boost: a strict
// reader of the exact layout that PlannerDataStorage::store gives a Boost
// binary archive (docs/FORMAT.md, "OMPL PlannerDataStorage"). It knows the
// file's size, and checks every count and every length against what is
// left before it allocates or reads, so no input can drive it past the end
// of the file or make it allocate more than the file can describe. Every
// refusal is an InputError naming the file, the byte offset and the record.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace rsec {

struct PlannerDataArchive {
  enum class VertexType : std::int32_t { Standard = 0, Start = 1, Goal = 2 };
  struct Edge {
    std::uint32_t from, to;  // vertex indices, both checked to be below vertexCount()
    double weight;           // as stored: not checked (rsec recomputes weights)
  };
  std::uint16_t boost_library_version = 0;
  std::size_t layout = 0;                   // which of the accepted ArchiveSpaces it is written for
  std::size_t state_size = 0;               // bytes of one serialized state (ArchiveSpace's)
  std::vector<unsigned char> states;        // vertex i's state at [i * state_size, (i + 1) * state_size)
  std::vector<VertexType> types;
  std::vector<Edge> edges;                  // directed, in the file's order

  std::size_t vertexCount() const { return types.size(); }
  std::span<const unsigned char> state(std::size_t i) const { return {states.data() + i * state_size, state_size}; }
};

// The state space the archive must have been written for, as OMPL gives
// them: StateSpace::computeSignature and getSerializationLength (56 for an
// SE3StateSpace).
struct ArchiveSpace {
  std::vector<int> signature;
  std::size_t state_size = 0;
  std::string description = "SE(3)";  // named when the file's signature differs
};

// `name` is the file named in errors; the archive must be written for one
// of `accepted` (its signature), and its states are of that one's size.
PlannerDataArchive parsePlannerDataArchive(const std::string& name, std::span<const std::byte> bytes,
                                           std::span<const ArchiveSpace> accepted);

}  // namespace rsec
