#include "batch/batch_plots.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "batch/job_record.h"
#include "rsec/core/spanner/spanner.h"

namespace rsec::app {

namespace fs = std::filesystem;

namespace {

// Averaged (x, y) points per series, as gnuplot data blocks, by increasing x
// (so that a curve of compressions does not double back).
std::string dataBlock(const std::map<std::string, std::map<double, std::pair<Mean, Mean>>>& series) {
  std::ostringstream s;
  for (const auto& [name, points] : series) {
    std::vector<std::pair<double, double>> xy;
    for (const auto& [_, p] : points) xy.emplace_back(p.first.get(), p.second.get());
    std::sort(xy.begin(), xy.end());
    s << "# " << name << "\n";
    for (const auto& [x, y] : xy) s << x << ' ' << y << '\n';
    s << "\n\n";
  }
  return s.str();
}

// A gnuplot single-quoted string: a quote inside is doubled.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Runs gnuplot on `script` given on its stdin (no shell: any path works).
bool runGnuplot(const std::string& script) {
  std::array<int, 2> fds{};
  if (::pipe(fds.data()) != 0) return false;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  char name[] = "gnuplot";
  char* argv[] = {name, nullptr};
  pid_t pid = 0;
  const bool spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ) == 0;
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  bool written = true;
  for (std::size_t at = 0; spawned && at < script.size();) {
    const ssize_t n = ::write(fds[1], script.data() + at, script.size() - at);
    if (n <= 0) {
      written = false;
      break;
    }
    at += static_cast<std::size_t>(n);
  }
  ::close(fds[1]);
  int status = 0;
  return spawned && ::waitpid(pid, &status, 0) == pid && written && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void plot(const std::string& dir, const std::string& name, const std::string& script) {
  for (const auto& [term, ext] : {std::pair{"pngcairo size 1400,700", "png"}, std::pair{"svg size 1400,700", "svg"}}) {
    const std::string output = dir + "/" + name + "." + ext;
    if (!runGnuplot("set terminal " + std::string(term) + " noenhanced\nset output " + quoted(output) + "\n" + script))
      std::fprintf(stderr, "rsec batch: warning: gnuplot failed on %s\n", output.c_str());
  }
}

}  // namespace

bool haveGnuplot() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / "gnuplot").c_str(), X_OK) == 0) return true;
  return false;
}

// Compression against drift (RSEC) and against k (SPANNER); per scenario,
// the Pareto view: average path length and worst query ratio against
// compression, every method on the same axes.
void plots(const BatchRows& rows, const std::string& dir, const std::string& setting) {
  using Series = std::map<std::string, std::map<double, std::pair<Mean, Mean>>>;
  Series by_drift, by_k;
  std::map<std::string, std::pair<Series, Series>> pareto;  // scenario -> (path length, worst ratio) per method
  for (const auto& [_, r] : rows) {
    if (r.original.setting != setting || r.original_job()) continue;
    const std::string& sc = r.original.scenario;
    const double compression = r.comparison.compression;
    if (const auto p = r.paperRsec(); p && p->heuristic == "deg_sum") {
      auto& point = by_drift[sc][p->drift];
      point.first.add(p->drift), point.second.add(compression);
    }
    if (const auto spanner_k = r.settings ? paperSpannerK(*r.settings) : std::nullopt) {
      const double k = *spanner_k;
      auto& point = by_k[sc][k];
      point.first.add(k), point.second.add(compression);
    }
    auto& [length, worst] = pareto[sc];
    auto& l = length[r.series()][r.along()];
    l.first.add(compression), l.second.add(100 * r.comparison.path_degradation);
    auto& w = worst[r.series()][r.along()];
    w.first.add(compression), w.second.add(r.comparison.worst_query_ratio);
  }
  const auto lines = [](const std::string& data_file, const Series& s) {
    std::string cmd = "plot ";
    int i = 0;
    for (const auto& [name, _] : s)
      cmd += (i ? ", " : "") + quoted(data_file) + " index " + std::to_string(i) + " with linespoints title " +
             quoted(name), ++i;
    return cmd + "\n";
  };
  const auto figure = [&](const std::string& name, const Series& s, const std::string& setup) {
    if (s.empty()) return;
    const std::string data = dir + "/" + name + ".dat";
    std::ofstream(data) << dataBlock(s);
    plot(dir, name, setup + lines(data, s));
  };
  figure("compression-vs-drift-" + setting, by_drift,
         "set title 'RSEC (deg_sum), " + setting + " setting'\nset xlabel 'drift bound'\nset ylabel 'compression factor'\n"
         "set logscale xy\nset key left top\n");
  figure("compression-vs-k-" + setting, by_k,
         "set title 'SPANNER, " + setting + " setting'\nset xlabel 'k'\nset ylabel 'compression factor'\nset key left top\n");
  for (const auto& [sc, panels] : pareto) {
    const std::string name = "pareto-" + setting + "-" + sc;
    std::string script = "set multiplot layout 1,2 title " +
                         quoted("Methods on " + sc + ", " + setting + " setting (lower right is better)") +
                         "\nset xlabel 'compression factor'\nset logscale x\nset key left top\n";
    const std::string length_data = dir + "/" + name + "-length.dat", worst_data = dir + "/" + name + "-worst.dat";
    std::ofstream(length_data) << dataBlock(panels.first);
    std::ofstream(worst_data) << dataBlock(panels.second);
    script += "set title 'average path length'\nset ylabel 'average path length (% of the original)'\n" +
              lines(length_data, panels.first);
    script += "set title 'worst query'\nset ylabel 'worst query ratio'\n" + lines(worst_data, panels.second);
    plot(dir, name, script + "unset multiplot\n");
  }
}

}  // namespace rsec::app
