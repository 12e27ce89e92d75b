#include "rsec/io/planner_data_archive.h"

#include <bit>
#include <algorithm>
#include <cstring>
#include <limits>
#include <string_view>

#include "rsec/io/errors.h"

namespace rsec {

namespace {

// What PlannerDataStorage writes, as Boost's binary archive lays it out
// (library versions 8 and later; every number little-endian):
//   archive  u64 22, "serialization::archive", u16 library version,
//            u8 sizeof int, long, float, double (4 8 4 8), i32 1 (byte order)
//   Header   class info, u64 marker "PDAM", u64 vertices, u64 edges,
//            u64 n, i32 signature[n]
//   vertex   [class info of the record], pointer to PlannerDataVertex,
//            i32 tag, u64 n, u8 state[n], i32 type
//   edge     [class info of the record], pointer to PlannerDataEdge,
//            [class info of std::pair], u32 from, u32 to, f64 weight
// Class info (written the first time a class appears) is i8 tracking and
// u32 version; a pointer is i16 class id (then the class info when the class
// is new) and u32 object id (objects numbered in order of appearance).
constexpr std::string_view kBoostSignature = "serialization::archive";
constexpr std::uint16_t kFirstKnownLibraryVersion = 8;  // Boost 1.47: today's sizes of class ids and versions
constexpr std::uint64_t kMarker = 0x5044414D;           // OMPL_PLANNER_DATA_ARCHIVE_MARKER ("PDAM")
constexpr std::size_t kPointerBytes = 2 + 4;            // class id and object id of a known class

static_assert(std::endian::native == std::endian::little, "the reader copies little-endian numbers as they are");

// The file's bytes, read front to back. Each read first checks what is left;
// a failure names the offset and the record being read.
class Cursor {
 public:
  Cursor(const std::string& name, std::span<const std::byte> bytes) : name_(name), bytes_(bytes) {}

  // The record that the reads after this belong to (named in errors).
  void record(const char* kind, std::size_t index = kNoIndex) { kind_ = kind, index_ = index; }

  template <typename T>
  T read(const char* field) {
    T value;
    std::memcpy(&value, take(sizeof value, field).data(), sizeof value);
    return value;
  }
  template <typename T>
  void expect(T expected, const char* field, const char* meaning) {
    const std::size_t at = pos_;
    const T found = read<T>(field);
    if (found != expected)
      fail(at, std::string(field) + " is " + std::to_string(found) + ", expected " + std::to_string(expected) + " (" +
                   meaning + ")");
  }
  std::span<const std::byte> take(std::size_t n, const char* field) {
    if (n > left()) fail(pos_, std::string("the file ends inside ") + field + " (" + std::to_string(n) + " bytes needed, " +
                                   std::to_string(left()) + " left): cut short?");
    const auto out = bytes_.subspan(pos_, n);
    pos_ += n;
    return out;
  }

  std::size_t left() const { return bytes_.size() - pos_; }
  std::size_t offset() const { return pos_; }
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    std::string where = "offset " + std::to_string(at);
    if (kind_) where += std::string(", ") + kind_ + (index_ == kNoIndex ? "" : " " + std::to_string(index_));
    throw InputError(name_, where, what);
  }

 private:
  static constexpr std::size_t kNoIndex = std::numeric_limits<std::size_t>::max();
  const std::string& name_;
  std::span<const std::byte> bytes_;
  std::size_t pos_ = 0;
  const char* kind_ = nullptr;
  std::size_t index_ = kNoIndex;
};

// Boost numbers classes in the order they first appear; OMPL's archive has
// exactly these, so each new one must take the next number.
class ClassIds {
 public:
  std::int16_t next() { return next_++; }

  // The class info of a class that is saved as an object, not through a pointer.
  void objectInfo(Cursor& in, const char* klass) {
    next();
    in.expect<std::int8_t>(0, klass, "tracking of an untracked class");
    in.expect<std::uint32_t>(0, klass, "class version");
  }
  // A pointer to an object of class `id` (assigned on first sight, where the
  // class info follows), which must be the next object.
  void pointer(Cursor& in, std::int16_t& id, const char* klass, std::uint64_t object) {
    const std::size_t at = in.offset();
    const auto found = in.read<std::int16_t>(klass);
    if (id < 0) {
      id = next();
      if (found == id) {
        in.expect<std::int8_t>(1, klass, "tracking of a class saved through pointers");
        in.expect<std::uint32_t>(0, klass, "class version");
      }
    }
    if (found != id)
      in.fail(at, std::string(klass) + " has class id " + std::to_string(found) + ", expected " + std::to_string(id) +
                      (found == -1 ? " (a null pointer)" : " (another class than OMPL's own, or a corrupt id)"));
    const std::size_t oid_at = in.offset();
    const auto oid = in.read<std::uint32_t>("object id");
    if (oid != object)
      in.fail(oid_at, "object id " + std::to_string(oid) + ", expected " + std::to_string(object) +
                          " (objects are numbered in order; OMPL never shares one)");
  }

 private:
  std::int16_t next_ = 0;
};

void readPreamble(Cursor& in, PlannerDataArchive& out) {
  in.record("archive header");
  const auto not_boost = [&] { in.fail(0, "not an OMPL PlannerData archive (not a Boost binary archive)"); };
  if (in.left() < 8 + kBoostSignature.size() || in.read<std::uint64_t>("Boost signature") != kBoostSignature.size())
    not_boost();
  if (std::memcmp(in.take(kBoostSignature.size(), "Boost signature").data(), kBoostSignature.data(), kBoostSignature.size()))
    not_boost();
  out.boost_library_version = in.read<std::uint16_t>("library version");
  if (out.boost_library_version < kFirstKnownLibraryVersion)
    in.fail(in.offset() - 2, "Boost archive library version " + std::to_string(out.boost_library_version) +
                                 " (Boost before 1.47), whose layout this reader does not know");
  for (const auto& [size, type] : {std::pair{4, "sizeof(int)"}, {8, "sizeof(long)"}, {4, "sizeof(float)"}, {8, "sizeof(double)"}})
    in.expect<std::uint8_t>(static_cast<std::uint8_t>(size), type, "written on a 64-bit Linux or macOS machine");
  in.expect<std::int32_t>(1, "byte order", "written on a little-endian machine");
}

// The counts, checked against what the rest of the file can hold before
// anything is allocated for them.
void readHeader(Cursor& in, ClassIds& ids, std::span<const ArchiveSpace> accepted, PlannerDataArchive& out,
                std::size_t& vertices, std::size_t& edges) {
  in.record("PlannerDataStorage header");
  ids.objectInfo(in, "header class");
  in.expect<std::uint64_t>(kMarker, "marker", "OMPL's PlannerData marker: not an OMPL PlannerData archive");
  const std::size_t counts_at = in.offset();
  const auto v = in.read<std::uint64_t>("vertex count"), e = in.read<std::uint64_t>("edge count");
  ids.next();  // std::vector<int>: numbered, but without class info
  const std::size_t signature_at = in.offset();
  const auto n = in.read<std::uint64_t>("signature length");
  if (n > in.left() / sizeof(int)) in.fail(signature_at, "signature length " + std::to_string(n) + " is more than the file holds");
  std::vector<int> signature(n);
  for (int& x : signature) x = in.read<std::int32_t>("signature");
  const auto match = std::find_if(accepted.begin(), accepted.end(), [&](const ArchiveSpace& a) { return a.signature == signature; });
  if (match == accepted.end()) {
    std::string names;
    for (const auto& a : accepted) names += (names.empty() ? "" : " or ") + a.description;
    in.fail(signature_at, "the state space's signature differs from the scenario's (not " + names +
                              ": another space, such as SE(2), SE(3) or a robot's joints of another count)");
  }
  out.layout = static_cast<std::size_t>(match - accepted.begin());
  out.state_size = match->state_size;
  const std::size_t min_vertex = kPointerBytes + 4 + 8 + out.state_size + 4, min_edge = kPointerBytes + 4 + 4 + 8;
  const std::size_t left = in.left();
  if (v > std::numeric_limits<std::uint32_t>::max() || v > left / min_vertex || e > (left - v * min_vertex) / min_edge)
    in.fail(counts_at, "claims " + std::to_string(v) + " vertices and " + std::to_string(e) + " edges, more than the " +
                           std::to_string(left) + " bytes after the header can hold (cut short, or a corrupt count)");
  vertices = v, edges = e;
}

void readVertices(Cursor& in, ClassIds& ids, PlannerDataArchive& out, std::size_t count) {
  out.states.reserve(count * out.state_size);
  out.types.reserve(count);
  std::int16_t vertex_class = -1;
  for (std::size_t i = 0; i < count; ++i) {
    in.record("vertex", i);
    if (i == 0) ids.objectInfo(in, "vertex record class");
    ids.pointer(in, vertex_class, "PlannerDataVertex", i);
    in.read<std::int32_t>("tag");
    const std::size_t length_at = in.offset();
    const auto length = in.read<std::uint64_t>("state length");
    if (i == 0) ids.next();  // std::vector<unsigned char>, as std::vector<int>
    if (length != out.state_size)
      in.fail(length_at, "a state of " + std::to_string(length) + " bytes, expected " + std::to_string(out.state_size) +
                             " (the scenario's state space)");
    const auto state = in.take(length, "state");
    const auto* first = reinterpret_cast<const unsigned char*>(state.data());
    out.states.insert(out.states.end(), first, first + length);
    const std::size_t type_at = in.offset();
    const auto type = in.read<std::int32_t>("vertex type");
    if (type < 0 || type > 2) in.fail(type_at, "vertex type " + std::to_string(type) + " (expected 0, 1 or 2)");
    out.types.push_back(static_cast<PlannerDataArchive::VertexType>(type));
  }
}

void readEdges(Cursor& in, ClassIds& ids, PlannerDataArchive& out, std::size_t count) {
  out.edges.reserve(count);
  std::int16_t edge_class = -1;
  const std::size_t vertices = out.vertexCount();
  for (std::size_t i = 0; i < count; ++i) {
    in.record("edge", i);
    if (i == 0) ids.objectInfo(in, "edge record class");
    ids.pointer(in, edge_class, "PlannerDataEdge", vertices + i);
    if (i == 0) ids.objectInfo(in, "endpoint pair class");
    const std::size_t ends_at = in.offset();
    const auto from = in.read<std::uint32_t>("from"), to = in.read<std::uint32_t>("to");
    if (from >= vertices || to >= vertices)
      in.fail(ends_at, "endpoints (" + std::to_string(from) + ", " + std::to_string(to) + ") of " +
                           std::to_string(vertices) + " vertices");
    out.edges.push_back({from, to, in.read<double>("weight")});
  }
}

}  // namespace

PlannerDataArchive parsePlannerDataArchive(const std::string& name, std::span<const std::byte> bytes,
                                           std::span<const ArchiveSpace> accepted) {
  Cursor in(name, bytes);
  PlannerDataArchive out;
  ClassIds ids;
  std::size_t vertices = 0, edges = 0;
  readPreamble(in, out);
  readHeader(in, ids, accepted, out, vertices, edges);
  readVertices(in, ids, out, vertices);
  readEdges(in, ids, out, edges);
  in.record("end of file");
  if (in.left()) in.fail(in.offset(), std::to_string(in.left()) + " bytes after the last edge");
  return out;
}

}  // namespace rsec
