#include "roadmap_h5.h"

#include <hdf5.h>

#include <array>
#include <filesystem>
#include <vector>

#include "atomic_file.h"
#include "input_error.h"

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
    if (!ok) throw InputError(target_, "", what);
  }

  std::string target_;
  Handle file_;
};

void appendState(std::vector<double>& out, const State& s) {
  out.insert(out.end(), {s.t.x(), s.t.y(), s.t.z(), s.q.x(), s.q.y(), s.q.z(), s.q.w()});
}

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), file_(open(path), H5Fclose) {}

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

  // Reads a dataset of the given class and element size with `cols` columns
  // (1: a vector), converting to T.
  template <typename T>
  std::vector<T> dataset(const char* name, H5T_class_t cls, std::size_t cols, hid_t memtype) const {
    Handle set(H5Dopen2(file_.get(), name, H5P_DEFAULT), H5Dclose);
    if (!set.ok()) fail(std::string("dataset ") + name, "missing");
    Handle type(H5Dget_type(set.get()), H5Tclose);
    if (H5Tget_class(type.get()) != cls || H5Tget_size(type.get()) != sizeof(T))
      fail(std::string("dataset ") + name, "wrong element type");
    Handle space(H5Dget_space(set.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    std::array<hsize_t, 2> dims{0, 0};
    if (rank != (cols == 1 ? 1 : 2) || H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0 ||
        (cols != 1 && dims[1] != cols))
      fail(std::string("dataset ") + name, "wrong shape (expected " + (cols == 1 ? std::string("(n,)") : "(n, " + std::to_string(cols) + ")") + ")");
    std::vector<T> data(dims[0] * cols);
    if (!data.empty() && H5Dread(set.get(), memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
      fail(std::string("dataset ") + name, "unreadable (truncated or corrupt)");
    return data;
  }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(path_, field, what);
  }

 private:
  hid_t open(const std::string& path) const {
    if (!std::filesystem::is_regular_file(path)) throw InputError(path, "", "file not found");
    if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path, "", "not an HDF5 file (corrupt or truncated?)");
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) throw InputError(path, "", "cannot open as HDF5 (corrupt or truncated?)");
    return f;
  }
  Handle openAttribute(const char* name) const {
    if (H5Aexists(file_.get(), name) <= 0) fail(std::string("attribute ") + name, "missing");
    return Handle(H5Aopen(file_.get(), name, H5P_DEFAULT), H5Aclose);
  }

  std::string path_;
  Handle file_;
};

std::vector<State> statesFrom(const std::vector<double>& rows) {
  std::vector<State> out(rows.size() / 7);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* r = &rows[7 * i];
    out[i].t = {r[0], r[1], r[2]};
    out[i].q = Eigen::Quaterniond(r[6], r[3], r[4], r[5]);
  }
  return out;
}

}  // namespace

void saveRoadmap(const std::string& path, const Roadmap& input, const RoadmapInfo& info) {
  silenceHdf5();
  const Roadmap g = input.compacted();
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
  for (const State& s : g.originals()) appendState(originals, s);

  AtomicFile file(path);
  {
    Writer w(file.tempPath(), path);
    w.attribute("format", kRoadmapFormat);
    w.attribute("format_version", static_cast<std::uint64_t>(kRoadmapFormatVersion));
    w.attribute("state_space", "SE3");
    w.attribute("scenario", info.scenario);
    w.attribute("scenario_hash", info.scenario_hash);
    w.attribute("generator", info.generator);
    w.attribute("parameters", info.parameters);
    w.attribute("seed", info.seed);
    w.attribute("rsec_version", info.rsec_version);
    w.dataset("states", H5T_IEEE_F64LE, states, 7);
    w.dataset("edges", H5T_STD_U32LE, edges, 2);
    w.dataset("weights", H5T_IEEE_F64LE, weights, 1);
    w.group("provenance");
    w.dataset("provenance/offsets", H5T_STD_U64LE, offsets, 1);
    w.dataset("provenance/ancestors", H5T_STD_U32LE, ancestors, 1);
    w.dataset("provenance/original_states", H5T_IEEE_F64LE, originals, 7);
  }  // closed before the rename
  file.commit();
}

StoredRoadmap loadRoadmap(const std::string& path) {
  silenceHdf5();
  const Reader r(path);
  if (r.stringAttribute("format") != kRoadmapFormat) r.fail("attribute format", "not an rsec roadmap");
  if (r.integerAttribute("format_version") != kRoadmapFormatVersion)
    r.fail("attribute format_version", "unsupported version (this rsec reads " + std::to_string(kRoadmapFormatVersion) + ")");
  if (r.stringAttribute("state_space") != "SE3") r.fail("attribute state_space", "only SE3 is supported");
  StoredRoadmap out;
  out.info = {r.stringAttribute("scenario"), r.integerAttribute("scenario_hash"), r.stringAttribute("generator"),
              r.stringAttribute("parameters"), r.integerAttribute("seed"), r.stringAttribute("rsec_version")};

  const auto states = statesFrom(r.dataset<double>("states", H5T_FLOAT, 7, H5T_NATIVE_DOUBLE));
  const auto edges = r.dataset<std::uint32_t>("edges", H5T_INTEGER, 2, H5T_NATIVE_UINT32);
  const auto weights = r.dataset<double>("weights", H5T_FLOAT, 1, H5T_NATIVE_DOUBLE);
  const auto offsets = r.dataset<std::uint64_t>("provenance/offsets", H5T_INTEGER, 1, H5T_NATIVE_UINT64);
  const auto ancestors = r.dataset<std::uint32_t>("provenance/ancestors", H5T_INTEGER, 1, H5T_NATIVE_UINT32);
  auto originals = statesFrom(r.dataset<double>("provenance/original_states", H5T_FLOAT, 7, H5T_NATIVE_DOUBLE));

  if (weights.size() * 2 != edges.size()) r.fail("dataset weights", "length differs from the number of edges");
  if (offsets.size() != states.size() + 1 || offsets.front() != 0 || offsets.back() != ancestors.size())
    r.fail("dataset provenance/offsets", "does not match states and ancestors");
  Roadmap& g = out.roadmap;
  for (std::size_t v = 0; v < states.size(); ++v) {
    if (offsets[v + 1] < offsets[v]) r.fail("dataset provenance/offsets", "not increasing");
    std::vector<VertexId> anc(ancestors.begin() + static_cast<std::ptrdiff_t>(offsets[v]),
                              ancestors.begin() + static_cast<std::ptrdiff_t>(offsets[v + 1]));
    for (VertexId a : anc)
      if (a >= originals.size()) r.fail("dataset provenance/ancestors", "ancestor id out of range");
    g.addVertex(states[v], std::move(anc));
  }
  g.setOriginals(std::move(originals));
  for (std::size_t e = 0; e < weights.size(); ++e) {
    const VertexId u = edges[2 * e], v = edges[2 * e + 1];
    if (u >= states.size() || v >= states.size()) r.fail("dataset edges", "endpoint out of range at row " + std::to_string(e));
    if (!g.addEdge(u, v, weights[e])) r.fail("dataset edges", "self-loop or duplicate edge at row " + std::to_string(e));
  }
  return out;
}

}  // namespace rsec
