#include "rsec/io/roadmap_h5.h"

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <span>
#include <sstream>
#include <vector>

#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"

namespace rsec {

namespace {

constexpr hsize_t kChunkRows = 65536;
constexpr hsize_t kMinRowsToChunk = 4096;

// RAII for an hid_t and its close function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its own error stack by default; we report errors ourselves.
void silenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

class Writer {
 public:
  explicit Writer(const std::string& path, const std::string& target)
      : target_(target), file_(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose) {
    require(file_.ok(), "cannot create file");
  }

  template <typename T>
  void dataset(const char* name, hid_t type, const std::vector<T>& data, hsize_t cols) {
    const hsize_t rows = cols ? data.size() / cols : 0;
    const std::array<hsize_t, 2> dims{rows, cols};
    const int rank = cols == 1 ? 1 : 2;
    Handle space(H5Screate_simple(rank, dims.data(), nullptr), H5Sclose);
    Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_obj_track_times(props.get(), false);  // no timestamps: the same roadmap gives the same bytes
    if (rows >= kMinRowsToChunk) {
      const std::array<hsize_t, 2> chunk{std::min(rows, kChunkRows), cols};
      H5Pset_chunk(props.get(), rank, chunk.data());
      H5Pset_shuffle(props.get());
      H5Pset_deflate(props.get(), 4);
    }
    Handle set(H5Dcreate2(file_.get(), name, type, space.get(), H5P_DEFAULT, props.get(), H5P_DEFAULT), H5Dclose);
    require(set.ok(), std::string("cannot create dataset ") + name);
    if (rows) require(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) >= 0,
                      std::string("cannot write dataset ") + name);
  }

  void group(const char* name) {
    Handle props(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    H5Pset_obj_track_times(props.get(), false);
    Handle g(H5Gcreate2(file_.get(), name, H5P_DEFAULT, props.get(), H5P_DEFAULT), H5Gclose);
    require(g.ok(), std::string("cannot create group ") + name);
  }

  void attribute(const char* name, const std::string& value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), std::max<std::size_t>(value.size(), 1));
    H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
    writeAttribute(name, type.get(), value.c_str());
  }
  void attribute(const char* name, std::uint64_t value) { writeAttribute(name, H5T_NATIVE_UINT64, &value); }

 private:
  void writeAttribute(const char* name, hid_t type, const void* value) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle attr(H5Acreate2(file_.get(), name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    require(attr.ok() && H5Awrite(attr.get(), type, value) >= 0, std::string("cannot write attribute ") + name);
  }
  void require(bool ok, const std::string& what) const {
    if (!ok) throw OutputError(target_, what);
  }

  std::string target_;
  Handle file_;
};

// What the state space decides of a file: the state_space attribute, the
// width of a state's row, how a state is written and read back.
std::string spaceName(const SE3Metric&) { return "SE3"; }
std::string spaceName(const JointSpace& space) { return std::string("R").append(std::to_string(space.dimension())); }
std::size_t stateWidth(const SE3Metric&) { return 7; }
std::size_t stateWidth(const JointSpace& space) { return static_cast<std::size_t>(space.dimension()); }

void appendState(std::vector<double>& out, const State& s) {
  out.insert(out.end(), {s.t.x(), s.t.y(), s.t.z(), s.q.x(), s.q.y(), s.q.z(), s.q.w()});
}
void appendState(std::vector<double>& out, const JointState& q) { out.insert(out.end(), q.data(), q.data() + q.size()); }

// The joint names, space-separated (URDF names have no spaces).
std::string jointNames(const JointSpace& space) {
  std::string names;
  for (const JointLimits& j : space.joints()) {
    if (!names.empty()) names += ' ';
    names += j.name;
  }
  return names;
}

// Deflate expands at most ~1032:1, so a compressed dataset cannot hold more
// than this many bytes per stored byte (plus one chunk).
constexpr hsize_t kMaxInflation = 1100;

struct Shape {
  hsize_t rows = 0;
  std::size_t cols = 1;
};

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), file_(openFile(path), H5Fclose) {}
  // An HDF5 file image in memory (HDF5's core driver), named `name` in errors.
  Reader(const std::string& name, std::span<const std::byte> image)
      : path_(name), file_(openImage(name, image), H5Fclose) {}

  std::string stringAttribute(const char* name) const {
    Handle attr = openAttribute(name);
    Handle type(H5Aget_type(attr.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
      fail(std::string("attribute ") + name, "not a fixed-length string");
    std::string value(H5Tget_size(type.get()), '\0');
    if (H5Aread(attr.get(), type.get(), value.data()) < 0) fail(std::string("attribute ") + name, "unreadable");
    value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
    return value;
  }

  std::uint64_t integerAttribute(const char* name) const {
    Handle attr = openAttribute(name);
    Handle type(H5Aget_type(attr.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_INTEGER) fail(std::string("attribute ") + name, "not an integer");
    std::uint64_t value = 0;
    if (H5Aread(attr.get(), H5T_NATIVE_UINT64, &value) < 0) fail(std::string("attribute ") + name, "unreadable");
    return value;
  }

  // A dataset of the given class and element size with `cols` columns (1: a
  // vector), converted to T. Its size is checked against what the file can
  // hold, and against `rows` when given, before anything is allocated.
  template <typename T>
  std::vector<T> dataset(const char* name, H5T_class_t cls, std::size_t cols, hid_t memtype,
                         std::optional<hsize_t> rows = std::nullopt) const {
    const std::string field = std::string("dataset ") + name;
    Handle set(H5Dopen2(file_.get(), name, H5P_DEFAULT), H5Dclose);
    if (!set.ok()) fail(field, "missing");
    Handle type(H5Dget_type(set.get()), H5Tclose);
    if (H5Tget_class(type.get()) != cls || H5Tget_size(type.get()) != sizeof(T)) fail(field, "wrong element type");
    const Shape shape = shapeOf(set.get(), field, cols);
    if (rows && shape.rows != *rows)
      fail(field, std::to_string(shape.rows) + " rows, expected " + std::to_string(*rows));
    if (shape.rows > capacity(set.get()) / (cols * sizeof(T)))
      fail(field, std::to_string(shape.rows) + " rows, more than the file holds (corrupt size)");
    std::vector<T> data(shape.rows * cols);
    if (!data.empty() && H5Dread(set.get(), memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
      fail(field, "unreadable (truncated or corrupt)");
    return data;
  }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(path_, field, what);
  }
  bool has(const char* attribute) const { return H5Aexists(file_.get(), attribute) > 0; }

 private:
  static hid_t openFile(const std::string& path) {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "file not found or not a regular file");
    if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path, "", "not an HDF5 file (corrupt or truncated?)");
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) throw InputError(path, "", "cannot open as HDF5 (corrupt or truncated?)");
    return f;
  }
  static hid_t openImage(const std::string& name, std::span<const std::byte> image) {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    const bool ok = !image.empty() && H5Pset_fapl_core(fapl.get(), image.size(), false) >= 0 &&
                    H5Pset_file_image(fapl.get(), const_cast<std::byte*>(image.data()), image.size()) >= 0;
    const hid_t f = ok ? H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl.get()) : -1;
    if (f < 0) throw InputError(name, "", "cannot open as HDF5 (corrupt or truncated?)");
    return f;
  }
  Handle openAttribute(const char* name) const {
    if (H5Aexists(file_.get(), name) <= 0) fail(std::string("attribute ") + name, "missing");
    return Handle(H5Aopen(file_.get(), name, H5P_DEFAULT), H5Aclose);
  }
  Shape shapeOf(hid_t set, const std::string& field, std::size_t cols) const {
    Handle space(H5Dget_space(set), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::array<hsize_t, 2> dims{0, 0};
    if (rank != (cols == 1 ? 1 : 2) || H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0 ||
        (cols != 1 && dims[1] != cols))
      fail(field, "wrong shape (expected " + (cols == 1 ? std::string("(n,)") : "(n, " + std::to_string(cols) + ")") + ")");
    return {dims[0], cols};
  }
  // The most bytes a dataset's stored data can expand to.
  hsize_t capacity(hid_t set) const {
    hsize_t file_bytes = 0;
    H5Fget_filesize(file_.get(), &file_bytes);
    Handle plist(H5Dget_create_plist(set), H5Pclose);
    if (H5Pget_layout(plist.get()) != H5D_CHUNKED) return file_bytes;
    std::array<hsize_t, 2> chunk{1, 1};
    const int rank = H5Pget_chunk(plist.get(), 2, chunk.data());
    const hsize_t chunk_elems = rank == 2 ? chunk[0] * chunk[1] : chunk[0];
    return H5Dget_storage_size(set) * kMaxInflation + chunk_elems * 8;
  }

  std::string path_;
  Handle file_;
};

void writeSpace(Writer& w, const SE3Metric& metric) { w.attribute("state_space", spaceName(metric)); }
void writeSpace(Writer& w, const JointSpace& space) {
  w.attribute("state_space", spaceName(space));
  w.attribute("joint_names", jointNames(space));
}

// A finite row's state; "" or why it is not one.
std::string parseState(const SE3Metric&, const double* x, State& out) {
  out.t = {x[0], x[1], x[2]};
  out.q = Eigen::Quaterniond(x[6], x[3], x[4], x[5]);
  return std::fabs(out.q.norm() - 1.0) > 1e-6 ? "quaternion not of unit norm" : "";
}
std::string parseState(const JointSpace& space, const double* x, JointState& out) {
  out = Eigen::Map<const JointState>(x, space.dimension());
  return "";
}

template <class Metric>
std::vector<typename Metric::State> statesFrom(const Reader& r, const Metric& metric, const char* field,
                                               const std::vector<double>& rows) {
  const std::size_t width = stateWidth(metric);
  std::vector<typename Metric::State> out(rows.size() / width);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* x = &rows[width * i];
    if (!std::all_of(x, x + width, [](double c) { return std::isfinite(c); }))
      r.fail(field, "row " + std::to_string(i) + " is not finite");
    if (const std::string why = parseState(metric, x, out[i]); !why.empty())
      r.fail(field, "row " + std::to_string(i) + ": " + why);
  }
  return out;
}

// The file's state space is the reader's: SE(3), or the scenario's joints by name.
void checkSpace(const Reader& r, const SE3Metric& metric) {
  if (r.stringAttribute("state_space") != spaceName(metric))
    r.fail("attribute state_space", "'" + r.stringAttribute("state_space") + "', not SE3: a robot's roadmap?");
}
void checkSpace(const Reader& r, const JointSpace& space) {
  const std::string found = r.stringAttribute("state_space");
  if (found != spaceName(space))
    r.fail("attribute state_space", "'" + found + "', but the scenario's robot has " +
                                        std::to_string(space.dimension()) + " joints (" + spaceName(space) + ")");
  if (r.stringAttribute("joint_names") != jointNames(space))
    r.fail("attribute joint_names", "'" + r.stringAttribute("joint_names") + "', but the scenario's joints are '" +
                                        jointNames(space) + "'");
}

// Ancestor lists: offsets start at 0, never go down and end at the list's
// size (all checked before any slicing); each list is strictly increasing
// and in range, and together they partition the originals.
std::vector<std::vector<VertexId>> ancestorsFrom(const Reader& r, const std::vector<std::uint64_t>& offsets,
                                                 const std::vector<std::uint32_t>& ancestors, std::size_t originals) {
  const char* field = "dataset provenance/offsets";
  if (offsets.front() != 0 || offsets.back() != ancestors.size())
    r.fail(field, "must start at 0 and end at the length of provenance/ancestors");
  for (std::size_t v = 0; v + 1 < offsets.size(); ++v)
    if (offsets[v + 1] < offsets[v]) r.fail(field, "decreases at row " + std::to_string(v + 1));
  if (ancestors.size() != originals)
    r.fail("dataset provenance/ancestors", "must list each of the " + std::to_string(originals) + " original vertices once");
  std::vector<bool> seen(originals, false);
  std::vector<std::vector<VertexId>> out(offsets.size() - 1);
  for (std::size_t v = 0; v < out.size(); ++v) {
    out[v].assign(ancestors.begin() + static_cast<std::ptrdiff_t>(offsets[v]),
                  ancestors.begin() + static_cast<std::ptrdiff_t>(offsets[v + 1]));
    for (std::size_t i = 0; i < out[v].size(); ++i) {
      const VertexId a = out[v][i];
      if (a >= originals || seen[a] || (i > 0 && out[v][i - 1] >= a))
        r.fail("dataset provenance/ancestors", "vertex " + std::to_string(v) + ": ancestors out of range, repeated or unsorted");
      seen[a] = true;
    }
  }
  return out;
}

// Whether each stored weight must be the distance of its endpoints (it
// cannot be re-derived without the scenario's joints, for a file read alone).
enum class Weights { Checked, AsStored };

template <class G>
void addEdges(const Reader& r, G& g, const std::vector<std::uint32_t>& edges, const std::vector<double>& weights,
              Weights check) {
  for (std::size_t e = 0; e < weights.size(); ++e) {
    const VertexId u = edges[2 * e], v = edges[2 * e + 1];
    const std::string row = "row " + std::to_string(e);
    if (u >= g.idBound() || v >= g.idBound()) r.fail("dataset edges", row + ": endpoint out of range");
    if (u >= v || (e > 0 && std::pair(edges[2 * e - 2], edges[2 * e - 1]) >= std::pair(u, v)))
      r.fail("dataset edges", row + ": rows must be (u, v) with u < v, sorted and distinct");
    if (check == Weights::Checked && !weightAgrees(weights[e], g.distance(g.state(u), g.state(v))))
      r.fail("dataset weights", row + ": weight " + std::to_string(weights[e]) + " is not the distance of its endpoints");
    g.addEdge(u, v, weights[e]);
  }
}

// The format and version checked, the info read.
RoadmapInfo infoOf(const Reader& r) {
  if (r.stringAttribute("format") != kRoadmapFormat) r.fail("attribute format", "not an rsec roadmap");
  if (r.integerAttribute("format_version") != kRoadmapFormatVersion)
    r.fail("attribute format_version", "unsupported version (this rsec reads " + std::to_string(kRoadmapFormatVersion) + ")");
  RoadmapInfo info{r.stringAttribute("scenario"), r.integerAttribute("scenario_hash"), r.stringAttribute("generator"),
                   r.stringAttribute("parameters"), r.integerAttribute("seed"), r.stringAttribute("rsec_version"),
                   r.has("scenario_path") ? r.stringAttribute("scenario_path") : ""};
  const std::string& generator = info.generator;
  if (generator.empty() || !std::ranges::all_of(generator, [](unsigned char c) { return std::islower(c) || std::isdigit(c) || c == '_'; }))
    r.fail("attribute generator", "'" + generator + "' is not a generator's name");
  return info;
}

template <class Metric>
BasicStoredRoadmap<BasicRoadmap<Metric>> readRoadmap(const Reader& r, const Metric& metric,
                                                     Weights check = Weights::Checked) {
  RoadmapInfo info = infoOf(r);
  checkSpace(r, metric);
  BasicStoredRoadmap<BasicRoadmap<Metric>> out{BasicRoadmap<Metric>(metric), std::move(info)};
  const std::string& generator = out.info.generator;

  const std::size_t width = stateWidth(metric);
  const auto states =
      statesFrom(r, metric, "dataset states", r.dataset<double>("states", H5T_FLOAT, width, H5T_NATIVE_DOUBLE));
  const auto edges = r.dataset<std::uint32_t>("edges", H5T_INTEGER, 2, H5T_NATIVE_UINT32);
  const auto weights = r.dataset<double>("weights", H5T_FLOAT, 1, H5T_NATIVE_DOUBLE, edges.size() / 2);
  const auto offsets =
      r.dataset<std::uint64_t>("provenance/offsets", H5T_INTEGER, 1, H5T_NATIVE_UINT64, states.size() + 1);
  const auto ancestors = r.dataset<std::uint32_t>("provenance/ancestors", H5T_INTEGER, 1, H5T_NATIVE_UINT32);
  auto originals = statesFrom(r, metric, "dataset provenance/original_states",
                              r.dataset<double>("provenance/original_states", H5T_FLOAT, width, H5T_NATIVE_DOUBLE));
  auto lists = ancestorsFrom(r, offsets, ancestors, originals.size());
  if (std::ranges::find(kOriginalGenerators, generator) != kOriginalGenerators.end())
    for (std::size_t v = 0; v < lists.size(); ++v)
      if (lists[v] != std::vector<VertexId>{static_cast<VertexId>(v)})
        r.fail("attribute generator",
               out.info.generator + ", but vertex " + std::to_string(v) + " is not its own single ancestor");
  auto& g = out.roadmap;
  for (std::size_t v = 0; v < states.size(); ++v) g.addVertex(states[v], std::move(lists[v]));
  g.setOriginals(std::move(originals));
  addEdges(r, g, edges, weights, check);
  return out;
}

}  // namespace

std::string rsecVersion() { return RSEC_VERSION; }

template <class Metric>
bool isOriginalRoadmap(const BasicRoadmap<Metric>& g) {
  if (g.originalCount() != g.vertexCount()) return false;
  for (VertexId v : g.vertexIds())
    if (g.ancestors(v).size() != 1 || g.ancestors(v)[0] != v) return false;
  return true;
}

template <class Metric>
void saveRoadmap(const std::string& path, const BasicRoadmap<Metric>& input, const RoadmapInfo& info) {
  silenceHdf5();
  const BasicRoadmap<Metric> g = input.compacted();
  const std::size_t width = stateWidth(g.metric());
  std::vector<double> states, weights, originals;
  std::vector<std::uint32_t> edges, ancestors;
  std::vector<std::uint64_t> offsets{0};
  for (VertexId v = 0; v < g.idBound(); ++v) {
    appendState(states, g.state(v));
    ancestors.insert(ancestors.end(), g.ancestors(v).begin(), g.ancestors(v).end());
    offsets.push_back(ancestors.size());
  }
  g.forEachEdge([&](VertexId u, VertexId v, double w) {
    edges.insert(edges.end(), {u, v});
    weights.push_back(w);
  });
  for (const auto& s : g.originals()) appendState(originals, s);

  AtomicFile file(path);
  {
    Writer w(file.tempPath(), path);
    w.attribute("format", kRoadmapFormat);
    w.attribute("format_version", static_cast<std::uint64_t>(kRoadmapFormatVersion));
    writeSpace(w, g.metric());
    w.attribute("scenario", info.scenario);
    w.attribute("scenario_hash", info.scenario_hash);
    w.attribute("generator", info.generator);
    w.attribute("parameters", info.parameters);
    w.attribute("seed", info.seed);
    w.attribute("rsec_version", info.rsec_version);
    w.attribute("scenario_path", info.scenario_path);
    w.dataset("states", H5T_IEEE_F64LE, states, width);
    w.dataset("edges", H5T_STD_U32LE, edges, 2);
    w.dataset("weights", H5T_IEEE_F64LE, weights, 1);
    w.group("provenance");
    w.dataset("provenance/offsets", H5T_STD_U64LE, offsets, 1);
    w.dataset("provenance/ancestors", H5T_STD_U32LE, ancestors, 1);
    w.dataset("provenance/original_states", H5T_IEEE_F64LE, originals, width);
  }  // closed before the rename
  file.commit();
}

StoredRoadmap loadRoadmap(const std::string& path) {
  silenceHdf5();
  return readRoadmap(Reader(path), SE3Metric());
}

namespace {

// A robot file's joints by name, without limits (each taken as continuous).
JointSpace namedJoints(const RoadmapHeader& header) {
  std::vector<JointLimits> joints;
  for (const auto& name : header.joint_names) joints.push_back({0, 0, true, 1.0, name});
  return JointSpace(joints);
}

}  // namespace

RoadmapHeader loadRoadmapHeader(const std::string& path) {
  silenceHdf5();
  const Reader r(path);
  RoadmapInfo info = infoOf(r);
  RoadmapHeader header{std::move(info), r.stringAttribute("state_space"), {}};
  if (header.isRobot()) {
    std::istringstream names(r.stringAttribute("joint_names"));
    for (std::string name; names >> name;) header.joint_names.push_back(name);
    if (header.joint_names.empty() || spaceName(namedJoints(header)) != header.state_space)
      r.fail("attribute joint_names", "names " + std::to_string(header.joint_names.size()) + " joints, but state_space is '" +
                                          header.state_space + "'");
  }
  return header;
}


StoredJointRoadmap loadJointRoadmap(const std::string& path, const JointSpace& space) {
  silenceHdf5();
  return readRoadmap(Reader(path), space);
}

StoredJointRoadmap loadJointRoadmapAlone(const std::string& path) {
  const RoadmapHeader header = loadRoadmapHeader(path);
  if (!header.isRobot()) throw InputError(path, "attribute state_space", "SE3: not a robot's roadmap");
  return readRoadmap(Reader(path), namedJoints(header), Weights::AsStored);
}

StoredRoadmap loadRoadmapImage(const std::string& name, std::span<const std::byte> image) {
  silenceHdf5();
  return readRoadmap(Reader(name, image), SE3Metric());
}

template bool isOriginalRoadmap(const Roadmap&);
template bool isOriginalRoadmap(const JointRoadmap&);
template void saveRoadmap(const std::string&, const Roadmap&, const RoadmapInfo&);
template void saveRoadmap(const std::string&, const JointRoadmap&, const RoadmapInfo&);

}  // namespace rsec
