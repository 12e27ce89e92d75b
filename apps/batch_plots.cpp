#include "batch_plots.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace rsec::app {

namespace fs = std::filesystem;

namespace {

// Averaged (x, y) points per series, as gnuplot data blocks.
std::string dataBlock(const std::map<std::string, std::map<double, std::pair<Mean, Mean>>>& series) {
  std::ostringstream s;
  for (const auto& [name, points] : series) {
    s << "# " << name << "\n";
    for (const auto& [_, p] : points) s << p.first.get() << ' ' << p.second.get() << '\n';
    s << "\n\n";
  }
  return s.str();
}

void plot(const std::string& dir, const std::string& name, const std::string& script) {
  for (const auto& [term, ext] : {std::pair{"pngcairo size 1000,800", "png"}, std::pair{"svg size 1000,800", "svg"}}) {
    const std::string gp = dir + "/" + name + "." + ext + ".gp";
    std::ofstream(gp) << "set terminal " << term << "\nset output '" << dir << "/" << name << "." << ext << "'\n"
                      << script;
    if (std::system(("gnuplot '" + gp + "' 2>/dev/null").c_str()) != 0)
      std::fprintf(stderr, "rsec batch: warning: gnuplot failed on %s\n", gp.c_str());
    fs::remove(gp);
  }
}

}  // namespace

bool haveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// Compression against drift (RSEC) and against k (SPANNER); degradation
// against compression for both, one panel per scenario.
void plots(const BatchRows& rows, const std::string& dir, const std::string& setting) {
  using Series = std::map<std::string, std::map<double, std::pair<Mean, Mean>>>;
  Series by_drift, by_k;
  std::map<std::string, Series> tradeoff;  // scenario -> {RSEC, SPANNER} -> points
  for (const auto& [_, r] : rows) {
    if (r.setting != setting) continue;
    if (r.kind == "rsec" && r.heuristic == "deg_sum") {
      auto& p = by_drift[r.scenario][r.drift];
      p.first.add(r.drift), p.second.add(r.compression);
      auto& t = tradeoff[r.scenario]["RSEC"][r.drift];
      t.first.add(r.compression), t.second.add(100 * r.degradation);
    }
    if (r.kind == "spanner") {
      auto& p = by_k[r.scenario][r.k];
      p.first.add(r.k), p.second.add(r.compression);
      auto& t = tradeoff[r.scenario]["SPANNER"][r.k];
      t.first.add(r.compression), t.second.add(100 * r.degradation);
    }
  }
  const auto lines = [](const std::string& data_file, const Series& s) {
    std::string cmd = "plot ";
    int i = 0;
    for (const auto& [name, _] : s)
      cmd += (i ? ", " : "") + std::string("'") + data_file + "' index " + std::to_string(i) + " with linespoints title '" +
             name + "'", ++i;
    return cmd + "\n";
  };
  const auto figure = [&](const std::string& name, const Series& s, const std::string& setup) {
    if (s.empty()) return;
    const std::string data = dir + "/" + name + ".dat";
    std::ofstream(data) << dataBlock(s);
    plot(dir, name, setup + lines(data, s));
  };
  figure("compression-vs-drift-" + setting, by_drift,
         "set title 'RSEC (deg\\_sum), " + setting + " setting'\nset xlabel 'drift bound'\nset ylabel 'compression factor'\n"
         "set logscale xy\nset key left top\n");
  figure("compression-vs-k-" + setting, by_k,
         "set title 'SPANNER, " + setting + " setting'\nset xlabel 'k'\nset ylabel 'compression factor'\nset key left top\n");
  if (tradeoff.empty()) return;
  // Two panels a row, as many rows as needed (one scenario: one panel).
  const std::size_t columns = std::min<std::size_t>(2, tradeoff.size()), rows_needed = (tradeoff.size() + 1) / 2;
  std::string script = "set multiplot layout " + std::to_string(rows_needed) + "," + std::to_string(columns) +
                       " title 'Path degradation against compression, " + setting + " setting'\n";
  for (const auto& [sc, s] : tradeoff) {
    const std::string data = dir + "/tradeoff-" + setting + "-" + sc + ".dat";
    std::ofstream(data) << dataBlock(s);
    script += "set title '" + sc + "'\nset xlabel 'compression factor'\nset ylabel 'average path length (%)'\n"
              "set logscale x\nset key left top\n" + lines(data, s);
  }
  plot(dir, "degradation-vs-compression-" + setting, script + "unset multiplot\n");
}

}  // namespace rsec::app
