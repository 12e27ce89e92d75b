#include "fuzz_inputs.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <span>
#include <string>

#include "errors.h"
#include "roadmap_h5.h"
#include "scenario_file.h"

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

void scenarioInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto mark = text.find("\n#mesh\n");
  writeText(sandbox() / "fuzz.cfg", text.substr(0, mark));
  writeText(sandbox() / "fuzz.obj", mark == std::string::npos ? "" : text.substr(mark + 7));
  try {
    const ScenarioFile f = parseScenarioFile((sandbox() / "fuzz.cfg").string());
    if (inSandbox(f.robot_mesh) && inSandbox(f.world_mesh)) loadScenario(f.path);
  } catch (const InputError&) {
  }
}

void roadmapInput(const std::uint8_t* data, std::size_t size) {
  try {
    loadRoadmapImage("fuzz.h5", std::as_bytes(std::span(data, size)));
  } catch (const InputError&) {
  }
}

}  // namespace rsec::fuzz
