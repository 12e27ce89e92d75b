#include "batch_report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "atomic_file.h"

namespace rsec::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One finished job, flattened.
struct Row {
  std::string setting, scenario, kind, heuristic;
  unsigned run = 0;
  std::uint64_t seed = 0;
  double drift = 0, k = 0;
  double vertices = 0, edges = 0, compression = 1, degradation = 1, mean_ratio = 1, worst_ratio = 1;
  double answered = 0, connectivity = 0, query_seconds = 0, sparsify_seconds = 0, collision_checks = 0;
  double original_vertices = 0, original_edges = 0, original_length = 0, original_connectivity = 0;
};

double num(const json& j, const char* key) { return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0; }

Row flatten(const json& j) {
  const json& o = j["original"];
  Row r;
  r.setting = o.value("setting", "");
  r.scenario = o.value("scenario", "");
  r.run = o.value("run", 0u);
  r.seed = o.value("seed", std::uint64_t{0});
  r.kind = j.value("kind", "");
  r.original_vertices = num(o, "vertices");
  r.original_edges = num(o, "edges");
  r.original_length = num(o, "mean_length");
  r.original_connectivity = num(o, "connectivity");
  if (r.kind == "original") {
    r.vertices = r.original_vertices, r.edges = r.original_edges, r.connectivity = r.original_connectivity;
    r.answered = num(o, "answered_share"), r.query_seconds = num(o, "mean_query_seconds");
    r.sparsify_seconds = num(j, "generate_seconds"), r.collision_checks = num(j, "generate_collision_checks");
    return r;
  }
  const json& p = j["parameters"];
  r.heuristic = p.value("heuristic", "");
  r.drift = num(p, "drift");
  r.k = num(p, "k");
  const json& e = j["evaluation"];
  const json& c = j["comparison"];
  r.vertices = num(e, "vertices"), r.edges = num(e, "edges"), r.answered = num(e, "answered_share");
  r.connectivity = num(e, "connectivity"), r.query_seconds = num(e, "mean_query_seconds");
  r.compression = num(c, "compression"), r.degradation = num(c, "path_degradation");
  r.mean_ratio = num(c, "mean_query_ratio"), r.worst_ratio = num(c, "worst_query_ratio");
  r.sparsify_seconds = num(j, "sparsify_seconds"), r.collision_checks = num(j, "collision_checks");
  return r;
}

std::vector<std::pair<json, Row>> readRows(const std::string& out) {
  std::vector<std::pair<json, Row>> rows;
  if (!fs::exists(out)) return rows;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().extension() == ".json" && e.path().parent_path().filename() == "jobs") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    json j = json::parse(in, nullptr, false);
    if (j.is_object() && j.contains("original")) {
      j.erase("lengths");  // per-query data stays in the job file
      rows.emplace_back(j, flatten(j));
    }
  }
  return rows;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Averages of a figure over the runs of each group.
struct Mean {
  double sum = 0;
  int n = 0;
  void add(double v) { sum += v, ++n; }
  double get() const { return n ? sum / n : 0; }
};

std::string csv(const std::vector<std::pair<json, Row>>& rows) {
  std::ostringstream s;
  s << "setting,scenario,run,seed,kind,heuristic,drift,k,vertices,edges,compression,path_degradation,"
       "mean_query_ratio,worst_query_ratio,answered_share,connectivity,mean_query_seconds,seconds,"
       "collision_checks,original_vertices,original_edges,original_mean_length\n";
  for (const auto& [_, r] : rows)
    s << r.setting << ',' << r.scenario << ',' << r.run << ',' << r.seed << ',' << r.kind << ',' << r.heuristic << ','
      << r.drift << ',' << r.k << ',' << r.vertices << ',' << r.edges << ',' << r.compression << ',' << r.degradation
      << ',' << r.mean_ratio << ',' << r.worst_ratio << ',' << r.answered << ',' << r.connectivity << ','
      << r.query_seconds << ',' << r.sparsify_seconds << ',' << r.collision_checks << ',' << r.original_vertices
      << ',' << r.original_edges << ',' << r.original_length << '\n';
  return s.str();
}

// Table I: per scenario, the original's figures and RSEC's per drift bound.
std::string tableOne(const std::vector<std::pair<json, Row>>& rows, const std::string& setting,
                     const std::string& heuristic) {
  std::set<double> drifts;
  std::set<std::string> scenarios;
  for (const auto& [_, r] : rows)
    if (r.setting == setting && r.kind == "rsec" && r.heuristic == heuristic) drifts.insert(r.drift), scenarios.insert(r.scenario);
  if (drifts.empty()) return {};
  std::ostringstream s;
  s << "\n### Table I (" << setting << " setting, " << heuristic << "): RSEC against the original, averaged over runs\n\n";
  s << "| scenario | figure | original |";
  for (double d : drifts) s << " d=" << d << " |";
  s << "\n|---|---|---|";
  for (std::size_t i = 0; i < drifts.size(); ++i) s << "---|";
  s << "\n";
  for (const auto& sc : scenarios) {
    Mean length, vertices, edges;
    std::map<double, Mean> deg, comp, vshare, eshare;
    for (const auto& [_, r] : rows) {
      if (r.setting != setting || r.scenario != sc) continue;
      if (r.kind == "original") length.add(r.original_length), vertices.add(r.vertices), edges.add(r.edges);
      if (r.kind != "rsec" || r.heuristic != heuristic) continue;
      deg[r.drift].add(r.degradation), comp[r.drift].add(r.compression);
      vshare[r.drift].add(r.vertices / r.original_vertices), eshare[r.drift].add(r.edges / r.original_edges);
    }
    const auto line = [&](const std::string& name, const std::string& original, std::map<double, Mean>& m,
                          double scale, const char* f) {
      s << "| " << sc << " | " << name << " | " << original << " |";
      for (double d : drifts) s << ' ' << fmt(f, scale * m[d].get()) << " |";
      s << "\n";
    };
    line("average path length", fmt("%.1f", length.get()), deg, 100, "%.1f%%");
    line("compression factor", "1", comp, 1, "%.2f");
    line("vertices", fmt("%.0f", vertices.get()), vshare, 100, "%.1f%%");
    line("edges", fmt("%.0f", edges.get()), eshare, 100, "%.1f%%");
  }
  return s.str();
}

std::string spannerTable(const std::vector<std::pair<json, Row>>& rows, const std::string& setting) {
  std::map<std::string, std::map<double, std::pair<Mean, Mean>>> by;
  for (const auto& [_, r] : rows)
    if (r.setting == setting && r.kind == "spanner") by[r.scenario][r.k].first.add(r.compression), by[r.scenario][r.k].second.add(r.degradation);
  if (by.empty()) return {};
  std::ostringstream s;
  s << "\n### SPANNER (" << setting << " setting): compression factor / average path length, averaged over runs\n\n";
  s << "| scenario | k: compression, path length |\n|---|---|\n";
  for (auto& [sc, ks] : by) {
    s << "| " << sc << " |";
    for (auto& [k, m] : ks) s << " k=" << k << ": " << fmt("%.2f", m.first.get()) << ", " << fmt("%.1f%%", 100 * m.second.get()) << ";";
    s << " |\n";
  }
  return s.str();
}

// Table II: connectivity of the original and of RSEC (deg_sum, one drift bound) per setting.
std::string tableTwo(const std::vector<std::pair<json, Row>>& rows, double drift) {
  std::set<std::string> settings, scenarios;
  std::map<std::pair<std::string, std::string>, std::pair<Mean, Mean>> m;
  for (const auto& [_, r] : rows) {
    const auto key = std::pair{r.setting, r.scenario};
    if (r.kind == "original") m[key].first.add(r.connectivity), settings.insert(r.setting), scenarios.insert(r.scenario);
    if (r.kind == "rsec" && r.heuristic == "deg_sum" && std::abs(r.drift - drift) < 1e-12) m[key].second.add(r.connectivity);
  }
  if (settings.empty()) return {};
  std::ostringstream s;
  s << "\n### Table II: probability to connect a random valid state (RSEC: deg_sum, d=" << drift << ")\n\n| scenario |";
  for (const auto& st : settings) s << ' ' << st << " PRM* | " << st << " RSEC |";
  s << "\n|---|";
  for (std::size_t i = 0; i < settings.size(); ++i) s << "---|---|";
  s << "\n";
  for (const auto& sc : scenarios) {
    s << "| " << sc << " |";
    for (const auto& st : settings) {
      const auto& [orig, rsec] = m[{st, sc}];
      s << ' ' << fmt("%.1f%%", 100 * orig.get()) << " | " << (rsec.n ? fmt("%.1f%%", 100 * rsec.get()) : "-") << " |";
    }
    s << "\n";
  }
  return s.str();
}

bool haveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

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

// Compression against drift (RSEC) and against k (SPANNER); degradation
// against compression for both, one panel per scenario.
void plots(const std::vector<std::pair<json, Row>>& rows, const std::string& dir, const std::string& setting) {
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
  std::string script = "set multiplot layout 2,2 title 'Path degradation against compression, " + setting + " setting'\n";
  for (const auto& [sc, s] : tradeoff) {
    const std::string data = dir + "/tradeoff-" + setting + "-" + sc + ".dat";
    std::ofstream(data) << dataBlock(s);
    script += "set title '" + sc + "'\nset xlabel 'compression factor'\nset ylabel 'average path length (%)'\n"
              "set logscale x\nset key left top\n" + lines(data, s);
  }
  plot(dir, "degradation-vs-compression-" + setting, script + "unset multiplot\n");
}

}  // namespace

ReportFiles writeBatchReport(const std::string& out, double table2_drift) {
  const auto rows = readRows(out);
  std::set<std::string> settings;
  std::map<std::string, std::set<std::string>> heuristics;
  for (const auto& [_, r] : rows) {
    settings.insert(r.setting);
    if (r.kind == "rsec") heuristics[r.setting].insert(r.heuristic);
  }
  std::string tables = "# rsec batch results\n\nAveraged over runs; generated by `rsec batch` from " + out + "/*/jobs/.\n";
  for (const auto& st : settings) {
    std::vector<std::pair<json, Row>> mine;
    std::string jsonl;
    for (const auto& row : rows)
      if (row.second.setting == st) mine.push_back(row), jsonl += row.first.dump() + "\n";
    writeFileAtomically(out + "/" + st + "/results.jsonl", jsonl);
    writeFileAtomically(out + "/" + st + "/results.csv", csv(mine));
    for (const auto& h : heuristics[st]) tables += tableOne(rows, st, h);
    tables += spannerTable(rows, st);
  }
  tables += tableTwo(rows, table2_drift);
  writeFileAtomically(out + "/tables.md", tables);
  ReportFiles files{rows.size(), false};
  if (!haveGnuplot()) {
    std::fprintf(stderr, "rsec batch: warning: gnuplot not found, plots skipped (apt-get install gnuplot-nox)\n");
    return files;
  }
  fs::create_directories(out + "/plots");
  for (const auto& st : settings) plots(rows, out + "/plots", st);
  files.plotted = true;
  return files;
}

}  // namespace rsec::app
