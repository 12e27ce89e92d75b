#include "batch_tables.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace rsec::app {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

std::string csv(const BatchRows& rows) {
  std::ostringstream s;
  s << std::setprecision(10);  // the default 6 digits would round counts such as 1,203,164 edges
  s << "setting,scenario,run,seed,kind,heuristic,drift,k,sparse_delta,relax,relax_stretch,max_stretch,vertices,edges,compression,path_degradation,"
       "mean_query_ratio,worst_query_ratio,answered_share,connectivity,mean_query_seconds,seconds,"
       "collision_checks,original_vertices,original_edges,original_mean_length\n";
  for (const auto& [_, r] : rows)
    s << r.setting << ',' << r.scenario << ',' << r.run << ',' << r.seed << ',' << r.kind << ',' << r.heuristic << ','
      << r.drift << ',' << r.k << ',' << r.delta << ',' << r.relax << ',' << r.relax_stretch << ',' << r.max_stretch
      << ',' << r.vertices << ',' << r.edges << ',' << r.compression << ',' << r.degradation
      << ',' << r.mean_ratio << ',' << r.worst_ratio << ',' << r.answered << ',' << r.connectivity << ','
      << r.query_seconds << ',' << r.sparsify_seconds << ',' << r.collision_checks << ',' << r.original_vertices
      << ',' << r.original_edges << ',' << r.original_length << '\n';
  return s.str();
}

// Table I: per scenario, the original's figures and RSEC's per drift bound.
std::string tableOne(const BatchRows& rows, const std::string& setting,
                     const std::string& heuristic) {
  std::set<double> drifts;
  std::set<std::string> scenarios;
  for (const auto& [_, r] : rows)
    if (r.setting == setting && isPaperRsec(r) && r.heuristic == heuristic) drifts.insert(r.drift), scenarios.insert(r.scenario);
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
      if (!isPaperRsec(r) || r.heuristic != heuristic) continue;
      deg[r.drift].add(r.degradation), comp[r.drift].add(r.compression);
      vshare[r.drift].add(r.vertices / r.original_vertices), eshare[r.drift].add(r.edges / r.original_edges);
    }
    const auto line = [&](const std::string& name, const std::string& original, std::map<double, Mean>& m,
                          double scale, const char* f) {
      s << "| " << sc << " | " << name << " | " << original << " |";
      for (double d : drifts) s << ' ' << (m[d].n ? fmt(f, scale * m[d].get()) : "-") << " |";
      s << "\n";
    };
    line("average path length", fmt("%.1f", length.get()), deg, 100, "%.1f%%");
    line("compression factor", "1", comp, 1, "%.2f");
    line("vertices", fmt("%.0f", vertices.get()), vshare, 100, "%.1f%%");
    line("edges", fmt("%.0f", edges.get()), eshare, 100, "%.1f%%");
    // Sweeps may be run with different run counts: say what each mean is of.
    s << "| " << sc << " | runs | " << length.n << " |";
    for (double d : drifts) s << ' ' << comp[d].n << " |";
    s << "\n";
  }
  return s.str();
}

std::string spannerTable(const BatchRows& rows, const std::string& setting) {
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

namespace {

// One point of a method's sweep, averaged over runs.
struct SweepPoint {
  Mean compression, degradation, worst, connectivity;
};
using Sweeps = std::map<std::string, std::map<std::string, std::map<double, SweepPoint>>>;  // scenario, series, sweep

Sweeps sweepsOf(const BatchRows& rows, const std::string& setting) {
  Sweeps by;
  for (const auto& [_, r] : rows) {
    if (r.setting != setting || r.kind == "original") continue;
    SweepPoint& p = by[r.scenario][seriesOf(r)][sweepOf(r)];
    p.compression.add(r.compression), p.degradation.add(r.degradation), p.worst.add(r.worst_ratio);
    p.connectivity.add(r.connectivity);
  }
  return by;
}

// The most compressed point whose figures pass `keep`, as "C (path %, worst W)".
template <typename Keep>
std::string best(const std::map<double, SweepPoint>& sweep, Keep keep) {
  const SweepPoint* found = nullptr;
  for (const auto& [_, p] : sweep)
    if (keep(p) && (!found || p.compression.get() > found->compression.get())) found = &p;
  if (!found) return "-";
  return fmt("%.1f", found->compression.get()) + " (" + fmt("%.1f%%", 100 * found->degradation.get()) + ", worst " +
         fmt("%.2f", found->worst.get()) + ")";
}

}  // namespace

std::string methodsTable(const BatchRows& rows, const std::string& setting) {
  const Sweeps by = sweepsOf(rows, setting);
  if (by.empty()) return {};
  std::ostringstream s;
  s << "\n### Methods (" << setting << " setting): the best compression at a bounded average path length\n\n"
       "Each cell: the largest compression factor (averaged over runs) of a point of the method's sweep whose "
       "average path length is within the bound, with that path length and the worst query ratio. The goal "
       "column also asks for a worst query ratio <= 1.5 and connectivity >= 99 %.\n\n"
       "| scenario | method | <= 101 % | <= 102 % | <= 105 % | goal: <= 102 %, worst <= 1.5, connectivity >= 99 % |\n"
       "|---|---|---|---|---|---|\n";
  for (const auto& [sc, series] : by)
    for (const auto& [name, sweep] : series) {
      s << "| " << sc << " | " << name << " |";
      for (double bound : {1.01, 1.02, 1.05})
        s << ' ' << best(sweep, [&](const SweepPoint& p) { return p.degradation.get() <= bound + 1e-12; }) << " |";
      s << ' ' << best(sweep, [](const SweepPoint& p) {
        return p.degradation.get() <= 1.02 + 1e-12 && p.worst.get() <= 1.5 && p.connectivity.get() >= 0.99;
      }) << " |\n";
    }
  return s.str();
}

// Table II: connectivity of the original and of RSEC (deg_sum, one drift bound) per setting.
std::string tableTwo(const BatchRows& rows, double drift) {
  const auto settings = settingsOf(rows);
  std::set<std::string> scenarios;
  std::map<std::pair<std::string, std::string>, std::pair<Mean, Mean>> m;
  for (const auto& [_, r] : rows) {
    const auto key = std::pair{r.setting, r.scenario};
    if (r.kind == "original") m[key].first.add(r.connectivity), scenarios.insert(r.scenario);
    if (isPaperRsec(r) && r.heuristic == "deg_sum" && std::abs(r.drift - drift) < 1e-12) m[key].second.add(r.connectivity);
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
      const auto share = [](const Mean& m) { return m.n ? fmt("%.1f%%", 100 * m.get()) : std::string("-"); };
      s << ' ' << share(orig) << " | " << share(rsec) << " |";
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace rsec::app
