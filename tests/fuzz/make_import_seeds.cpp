// Writes the seeds of the importers' fuzz targets into OUT_DIR/archive and
// OUT_DIR/graphml: make_import_seeds OUT_DIR. Each file is one that OMPL or
// rsec really writes for the built-in easy scenario: OMPL PRMstar's own
// roadmap, an rsec PRM* roadmap as `rsec export` writes it, one with two
// components, an empty one, and one cut short.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ompl_archives.h"
#include "rsec/core/base/executor.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/io/ompl_files.h"
#include "rsec/io/scenario_file.h"

namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string readBack(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The archive and GraphML `rsec export` writes of g.
rsec::test::OmplFiles exported(const rsec::Roadmap& g, const rsec::Scenario& s, const fs::path& dir) {
  rsec::exportPlannerData((dir / "tmp.ompl").string(), g, s);
  rsec::exportGraphML((dir / "tmp.graphml").string(), g, s);
  rsec::test::OmplFiles out{readBack(dir / "tmp.ompl"), readBack(dir / "tmp.graphml")};
  fs::remove(dir / "tmp.ompl"), fs::remove(dir / "tmp.graphml");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_import_seeds OUT_DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  fs::create_directories(out / "archive"), fs::create_directories(out / "graphml");
  const rsec::Scenario s = rsec::loadScenario("easy");
  const rsec::SerialExecutor serial;
  rsec::PrmSettings prm;
  prm.vertices = 30;
  const rsec::Roadmap g = rsec::PrmStar(s, prm, serial).build();
  rsec::Roadmap two = g;
  for (rsec::VertexId v = 0; v < 15; ++v)
    for (rsec::VertexId w = 15; w < 30; ++w) two.removeEdge(v, w);
  const std::pair<const char*, rsec::test::OmplFiles> seeds[] = {{"prmstar", rsec::test::prmStarFiles(s, 30)},
                                                                 {"rsec-export", exported(g, s, out)},
                                                                 {"two-components", exported(two, s, out)},
                                                                 {"empty", exported(rsec::Roadmap(), s, out)}};
  for (const auto& [name, files] : seeds) {
    write(out / "archive" / (std::string(name) + ".ompl"), files.archive);
    write(out / "graphml" / (std::string(name) + ".graphml"), files.graphml);
  }
  const auto& full = seeds[1].second;
  write(out / "archive" / "cut.ompl", full.archive.substr(0, full.archive.size() * 2 / 3));
  write(out / "graphml" / "cut.graphml", full.graphml.substr(0, full.graphml.size() * 2 / 3));
  return 0;
}
