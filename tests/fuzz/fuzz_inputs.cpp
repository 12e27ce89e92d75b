#include "fuzz_inputs.h"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <span>
#include <string>

#include "rsec/core/base/executor.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/io/errors.h"
#include "rsec/io/moveit_yaml.h"
#include "rsec/io/ompl_files.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/scenario_file.h"

namespace rsec::fuzz {

namespace fs = std::filesystem;

namespace {

constexpr const char* kBox =
    "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n"
    "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// A private directory per process, removed at exit.
const fs::path& sandbox() {
  static const struct Sandbox {
    fs::path dir = fs::temp_directory_path() / ("rsec-fuzz-" + std::to_string(::getpid()));
    Sandbox() {
      fs::create_directories(dir);
      writeText(dir / "box.obj", kBox);
    }
    ~Sandbox() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } box;
  return box.dir;
}

// A mutated .cfg may name any path: only meshes in the sandbox are loaded.
bool inSandbox(const std::string& mesh) {
  std::error_code ec;
  return fs::weakly_canonical(fs::path(mesh), ec).parent_path() == fs::weakly_canonical(sandbox(), ec);
}

}  // namespace

bool scenarioInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto mark = text.find("\n#mesh\n");
  writeText(sandbox() / "fuzz.cfg", text.substr(0, mark));
  writeText(sandbox() / "fuzz.obj", mark == std::string::npos ? "" : text.substr(mark + 7));
  try {
    const ScenarioFile f = parseScenarioFile((sandbox() / "fuzz.cfg").string());
    if (inSandbox(f.robot_mesh) && inSandbox(f.world_mesh)) loadScenario(f.path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

namespace {

// The text as a file, read by `read`: true when it read, false on an InputError.
template <class Read>
bool yamlInput(const std::uint8_t* data, std::size_t size, Read&& read) {
  const fs::path file = sandbox() / "fuzz.yaml";
  writeText(file, std::string(reinterpret_cast<const char*>(data), size));
  try {
    read(file.string());
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

bool sceneInput(const std::uint8_t* data, std::size_t size) {
  return yamlInput(data, size, [](const std::string& f) { loadPlanningScene(f); });
}

bool requestInput(const std::uint8_t* data, std::size_t size) {
  return yamlInput(data, size, [](const std::string& f) { loadMotionPlanRequest(f); });
}

namespace {

// Records, each: a tag byte, a name-length byte, the name, a body.
//   'S' string attribute: u16 length, then the bytes
//   'U' uint64 attribute: 8 bytes
//   'F', 'W', 'L' dataset of float64, uint32, uint64: u64 rows, u8 columns
//     (1: a vector), then its data, as much as the input holds (zeros after).
// A dataset of more than 1 MiB is made chunked and left unwritten, as a
// corrupt size would claim. Integers are little-endian; a record the input
// ends inside, or that HDF5 refuses (a bad or repeated name), is dropped.
constexpr hsize_t kMaxWrittenBytes = 1 << 20;

struct Type {
  char tag;
  hid_t file, memory;
  std::size_t size;
};
const std::array<Type, 3> kTypes{{{'F', H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 8},
                                  {'W', H5T_STD_U32LE, H5T_NATIVE_UINT32, 4},
                                  {'L', H5T_STD_U64LE, H5T_NATIVE_UINT64, 8}}};

class Records {
 public:
  Records(const std::uint8_t* data, std::size_t size) : p_(data), left_(size) {}
  bool take(void* out, std::size_t n) {
    if (n > left_) return false;
    std::memcpy(out, p_, n);
    p_ += n, left_ -= n;
    return true;
  }
  std::string bytes(std::size_t n) {
    n = std::min(n, left_);
    std::string out(reinterpret_cast<const char*>(p_), n);
    p_ += n, left_ -= n;
    return out;
  }

 private:
  const std::uint8_t* p_;
  std::size_t left_;
};

void attribute(hid_t file, const std::string& name, hid_t type, const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) H5Awrite(attr, type, value), H5Aclose(attr);
  H5Sclose(space);
}

void dataset(hid_t file, const std::string& name, const Type& type, std::uint64_t rows, std::uint8_t cols,
             Records& in) {
  const std::array<hsize_t, 2> dims{rows, cols};
  const int rank = cols == 1 ? 1 : 2;
  const hsize_t bytes = cols ? rows * cols * type.size : 0;
  const bool huge = cols == 0 || rows > kMaxWrittenBytes || bytes > kMaxWrittenBytes;
  const hid_t space = H5Screate_simple(rank, dims.data(), nullptr);
  const hid_t create = H5Pcreate(H5P_DATASET_CREATE);
  const std::array<hsize_t, 2> chunk{1024, std::max<hsize_t>(cols, 1)};
  if (huge) H5Pset_chunk(create, rank, chunk.data());
  const hid_t links = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(links, 1);
  const hid_t set = H5Dcreate2(file, name.c_str(), type.file, space, links, create, H5P_DEFAULT);
  if (set >= 0 && !huge && bytes > 0) {
    std::string data = in.bytes(bytes);
    data.resize(bytes, '\0');
    H5Dwrite(set, type.memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  }
  if (set >= 0) H5Dclose(set);
  H5Pclose(links);
  H5Pclose(create);
  H5Sclose(space);
}

void writeRecords(hid_t file, Records in) {
  for (char tag = 0; in.take(&tag, 1);) {
    std::uint8_t length = 0;
    if (!in.take(&length, 1)) return;
    const std::string name = in.bytes(length);
    if (tag == 'S') {
      std::uint16_t n = 0;
      if (!in.take(&n, 2)) return;
      const std::string value = in.bytes(n);
      const hid_t type = H5Tcopy(H5T_C_S1);
      H5Tset_size(type, std::max<std::size_t>(value.size(), 1));
      attribute(file, name, type, value.c_str());
      H5Tclose(type);
    } else if (tag == 'U') {
      std::uint64_t value = 0;
      if (!in.take(&value, 8)) return;
      attribute(file, name, H5T_STD_U64LE, &value);
    } else {
      const auto type = std::ranges::find(kTypes, tag, &Type::tag);
      std::uint64_t rows = 0;
      std::uint8_t cols = 0;
      if (type == kTypes.end() || !in.take(&rows, 8) || !in.take(&cols, 1)) return;
      dataset(file, name, *type, rows, cols, in);
    }
  }
}

// The records as an HDF5 file image (HDF5's core driver, never on disk).
std::string imageOf(const std::uint8_t* data, std::size_t size) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 1 << 16, false);
  const hid_t file = H5Fcreate("records.h5", H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  writeRecords(file, Records(data, size));
  H5Fflush(file, H5F_SCOPE_GLOBAL);
  std::string image(static_cast<std::size_t>(std::max<ssize_t>(H5Fget_file_image(file, nullptr, 0), 0)), '\0');
  H5Fget_file_image(file, image.data(), image.size());
  H5Fclose(file);
  return image;
}

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

void putName(std::string& out, char tag, const std::string& name) {
  out += tag;
  out += static_cast<char>(name.size());
  out += name;
}

}  // namespace

bool roadmapInput(const std::uint8_t* data, std::size_t size) {
  const std::string image = imageOf(data, size);
  return roadmapImageInput(reinterpret_cast<const std::uint8_t*>(image.data()), image.size());
}

bool roadmapImageInput(const std::uint8_t* data, std::size_t size) {
  try {
    loadRoadmapImage("fuzz.h5", std::as_bytes(std::span(data, size)));
    return true;
  } catch (const InputError&) {
    return false;
  }
}

std::string recordsOfRoadmapFile(const std::string& path) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  std::string out;
  for (const char* name : {"format", "state_space", "scenario", "generator", "parameters", "rsec_version", "scenario_path"}) {
    const hid_t attr = H5Aopen(file, name, H5P_DEFAULT);
    const hid_t type = H5Aget_type(attr);
    std::string value(H5Tget_size(type), '\0');
    H5Aread(attr, type, value.data());
    value.resize(std::min(value.find('\0'), value.size()));
    putName(out, 'S', name);
    put(out, static_cast<std::uint16_t>(value.size()));
    out += value;
    H5Tclose(type), H5Aclose(attr);
  }
  for (const char* name : {"format_version", "scenario_hash", "seed"}) {
    std::uint64_t value = 0;
    const hid_t attr = H5Aopen(file, name, H5P_DEFAULT);
    H5Aread(attr, H5T_NATIVE_UINT64, &value);
    H5Aclose(attr);
    putName(out, 'U', name);
    put(out, value);
  }
  for (const auto& [name, tag] : {std::pair{"states", 'F'}, {"edges", 'W'}, {"weights", 'F'}, {"provenance/offsets", 'L'},
                                  {"provenance/ancestors", 'W'}, {"provenance/original_states", 'F'}}) {
    const Type& type = *std::ranges::find(kTypes, tag, &Type::tag);
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    std::array<hsize_t, 2> dims{0, 1};
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    std::string data(dims[0] * dims[1] * type.size, '\0');
    if (!data.empty()) H5Dread(set, type.memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
    putName(out, tag, name);
    put(out, static_cast<std::uint64_t>(dims[0]));
    put(out, static_cast<std::uint8_t>(dims[1]));
    out += data;
    H5Sclose(space), H5Dclose(set);
  }
  H5Fclose(file);
  return out;
}

namespace {

// Imports with `import`; whatever it accepts must survive rsec's own reader
// and roadmap check, as `rsec import` promises.
template <typename Import>
bool importInput(Import import) {
  static const Scenario scenario = loadScenario("easy");
  ImportedRoadmap in;
  try {
    in = import(scenario);
  } catch (const InputError&) {
    return false;
  }
  const SerialExecutor serial;
  const Roadmap g = withoutDefects(in.roadmap, findDefects(scenario, in.roadmap, serial));
  const std::string out = (sandbox() / "imported.h5").string();
  saveRoadmap(out, g, {"easy", scenario.hash, "ompl_import", "{}", 0, rsecVersion(), ""});
  std::vector<std::string> problems;
  try {
    problems = checkRoadmap(scenario, loadRoadmap(out).roadmap, serial);
  } catch (const InputError& e) {
    problems = {e.what()};
  }
  if (problems.empty()) return true;
  std::fprintf(stderr, "an imported roadmap that rsec refuses: %s\n", problems.front().c_str());
  std::abort();
}

}  // namespace

bool archiveInput(const std::uint8_t* data, std::size_t size) {
  return importInput([&](const Scenario& s) {
    return importPlannerDataImage("fuzz.ompl", std::as_bytes(std::span(data, size)), s);
  });
}

bool graphmlInput(const std::uint8_t* data, std::size_t size) {
  return importInput([&](const Scenario& s) {
    return importGraphMLImage("fuzz.graphml", std::string_view(reinterpret_cast<const char*>(data), size), s);
  });
}

}  // namespace rsec::fuzz
