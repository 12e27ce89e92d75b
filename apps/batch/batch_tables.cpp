#include "batch/batch_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "rsec/core/spanner/spanner.h"

namespace rsec::app {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

namespace {

// A row's figures; an original job's are its roadmap's own.
double vertexCount(const JobRecord& r) { return static_cast<double>(r.original_job() ? r.original.vertices : r.evaluation.vertices); }
double edgeCount(const JobRecord& r) { return static_cast<double>(r.original_job() ? r.original.edges : r.evaluation.edges); }

// The CSV's parameter columns: every parameter a batch sweeps, in the registry's order.
std::vector<std::string> sweptParams() {
  std::vector<std::string> names;
  for (const Method& m : methods())
    for (const Axis& a : batchMethod(m).sweep)
      if (std::ranges::find(names, a.param) == names.end()) names.push_back(a.param);
  return names;
}

// Job files before rsec 0.3 hold no per-query lengths, so no 95th percentile
// or worst long query: the tables leave those out rather than count them 0.
bool hasPerQueryFigures(const JobRecord& r) { return !r.comparison.queries.empty(); }

// A per-query figure as a CSV cell: 1 for an original, empty where unknown.
std::string perQuery(const JobRecord& r, double figure) {
  if (r.original_job()) return "1";
  if (!hasPerQueryFigures(r)) return "";
  std::ostringstream s;
  s << std::setprecision(10) << figure;
  return s.str();
}

}  // namespace

std::string csv(const BatchRows& rows) {
  const auto params = sweptParams();
  std::ostringstream s;
  s << std::setprecision(10);  // the default 6 digits would round counts such as 1,203,164 edges
  s << "setting,scenario,run,seed,kind";
  for (const auto& p : params) s << ',' << p;
  s << ",vertices,edges,compression,path_degradation,mean_query_ratio,p95_query_ratio,worst_query_ratio,"
       "worst_long_query_ratio,answered_share,connectivity,"
       "mean_query_seconds,seconds,collision_checks,original_vertices,original_edges,original_mean_length,"
       "simplified_path_degradation,simplified_p95_query_ratio,simplified_worst_query_ratio\n";
  for (const auto& [_, r] : rows) {
    const auto& o = r.original;
    const bool orig = r.original_job();
    s << o.setting << ',' << o.scenario << ',' << o.run << ',' << o.seed << ',' << (orig ? "original" : r.method->name());
    for (const auto& p : params) s << ',' << (orig ? std::nullopt : r.method->text(*r.settings, p)).value_or("");
    s << ',' << vertexCount(r) << ',' << edgeCount(r) << ',' << (orig ? 1 : r.comparison.compression) << ','
      << (orig ? 1 : r.comparison.path_degradation) << ',' << (orig ? 1 : r.comparison.mean_query_ratio) << ','
      << perQuery(r, r.comparison.p95_query_ratio) << ',' << (orig ? 1 : r.comparison.worst_query_ratio) << ','
      << perQuery(r, r.comparison.worst_long_query_ratio) << ',' << (orig ? o.answered_share : r.evaluation.answered_share)
      << ',' << (orig ? o.connectivity : r.evaluation.connectivity) << ','
      << (orig ? o.mean_query_seconds : r.evaluation.mean_query_seconds) << ','
      << (orig ? r.generate_seconds : r.sparsify_seconds) << ','
      << (orig ? r.generate_collision_checks : r.collision_checks) << ',' << o.vertices << ',' << o.edges << ','
      << o.mean_length << ',';
    if (r.simplified)
      s << r.simplified->path_degradation << ',' << r.simplified->p95_query_ratio << ',' << r.simplified->worst_query_ratio;
    else
      s << ",,";
    s << '\n';
  }
  return s.str();
}

// Table I: per scenario, the original's figures and RSEC's per drift bound.
std::string tableOne(const BatchRows& rows, const std::string& setting, const std::string& heuristic) {
  std::set<double> drifts;
  std::set<std::string> scenarios;
  // The paper's RSEC of this setting and order.
  const auto shown = [&](const JobRecord& r) -> std::optional<PaperRsecPoint> {
    const auto p = r.paperRsec();
    return p && r.original.setting == setting && p->heuristic == heuristic ? p : std::nullopt;
  };
  for (const auto& [_, r] : rows)
    if (const auto p = shown(r)) drifts.insert(p->drift), scenarios.insert(r.original.scenario);
  if (drifts.empty()) return {};
  std::ostringstream s;
  s << "\n### Table I (" << setting << " setting, " << heuristic
    << "): RSEC against the original, averaged over runs\n\n";
  s << "| scenario | figure | original |";
  for (double d : drifts) s << " d=" << d << " |";
  s << "\n|---|---|---|";
  for (std::size_t i = 0; i < drifts.size(); ++i) s << "---|";
  s << "\n";
  for (const auto& sc : scenarios) {
    Mean length, vertices, edges;
    std::map<double, Mean> deg, comp, vshare, eshare;
    for (const auto& [_, r] : rows) {
      if (r.original.setting != setting || r.original.scenario != sc) continue;
      if (r.original_job()) length.add(r.original.mean_length), vertices.add(vertexCount(r)), edges.add(edgeCount(r));
      const auto p = shown(r);
      if (!p) continue;
      deg[p->drift].add(r.comparison.path_degradation), comp[p->drift].add(r.comparison.compression);
      vshare[p->drift].add(vertexCount(r) / static_cast<double>(r.original.vertices));
      eshare[p->drift].add(edgeCount(r) / static_cast<double>(r.original.edges));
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
    if (const auto k = r.settings ? paperSpannerK(*r.settings) : std::nullopt; k && r.original.setting == setting) {
      auto& point = by[r.original.scenario][*k];
      point.first.add(r.comparison.compression), point.second.add(r.comparison.path_degradation);
    }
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
  Mean compression, degradation, p95, worst, worst_long, connectivity;
  Mean simplified_degradation, simplified_p95, simplified_worst;  // of the runs with --simplify
};
using Sweeps = std::map<std::string, std::map<std::string, std::map<double, SweepPoint>>>;  // scenario, series, sweep

Sweeps sweepsOf(const BatchRows& rows, const std::string& setting) {
  Sweeps by;
  for (const auto& [_, r] : rows) {
    if (r.original.setting != setting || r.original_job()) continue;
    SweepPoint& p = by[r.original.scenario][r.series()][r.along()];
    p.compression.add(r.comparison.compression), p.degradation.add(r.comparison.path_degradation);
    p.worst.add(r.comparison.worst_query_ratio), p.connectivity.add(r.evaluation.connectivity);
    if (hasPerQueryFigures(r))
      p.p95.add(r.comparison.p95_query_ratio), p.worst_long.add(r.comparison.worst_long_query_ratio);
    if (const auto& c = r.simplified) {
      p.simplified_degradation.add(c->path_degradation), p.simplified_p95.add(c->p95_query_ratio);
      p.simplified_worst.add(c->worst_query_ratio);
    }
  }
  return by;
}

// The most compressed point whose figures pass `keep`, as "C (path %, p95 P,
// worst W, long L)", with ", simplified worst S" when `simplified`.
template <typename Keep>
std::string best(const std::map<double, SweepPoint>& sweep, Keep keep, bool simplified = false) {
  const SweepPoint* found = nullptr;
  for (const auto& [_, p] : sweep)
    if (keep(p) && (!found || p.compression.get() > found->compression.get())) found = &p;
  if (!found) return "-";
  const auto ratio = [](const Mean& m) { return m.n ? fmt("%.2f", m.get()) : std::string("-"); };
  return fmt("%.1f", found->compression.get()) + " (" + fmt("%.1f%%", 100 * found->degradation.get()) + ", p95 " +
         ratio(found->p95) + ", worst " + ratio(found->worst) + ", long " + ratio(found->worst_long) +
         (simplified ? ", simplified worst " + fmt("%.2f", found->simplified_worst.get()) : "") + ")";
}

}  // namespace

std::string methodsTable(const BatchRows& rows, const std::string& setting) {
  const Sweeps by = sweepsOf(rows, setting);
  if (by.empty()) return {};
  std::ostringstream s;
  s << "\n### Methods (" << setting << " setting): the best compression at a bounded average path length\n\n"
       "Each cell: the largest compression factor (averaged over runs) of a point of the method's sweep whose "
       "average path length is within the bound, with that path length and the per-query ratios: 95th "
       "percentile, worst, and worst among queries at least the median original length (long). The goal "
       "column also asks for a worst query ratio <= 1.5 and connectivity >= 99 %; its simplified variant asks "
       "the worst ratio of the simplified paths instead (batch --simplify).\n\n"
       "| scenario | method | <= 101 % | <= 102 % | <= 105 % | goal: <= 102 %, worst <= 1.5, connectivity >= 99 % "
       "| goal, simplified worst <= 1.5 |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const auto& [sc, series] : by)
    for (const auto& [name, sweep] : series) {
      s << "| " << sc << " | " << name << " |";
      for (double bound : {1.01, 1.02, 1.05})
        s << ' ' << best(sweep, [&](const SweepPoint& p) { return p.degradation.get() <= bound + 1e-12; }) << " |";
      s << ' ' << best(sweep, [](const SweepPoint& p) {
        return p.degradation.get() <= 1.02 + 1e-12 && p.worst.get() <= 1.5 && p.connectivity.get() >= 0.99;
      }) << " | " << best(sweep, [](const SweepPoint& p) {
        return p.simplified_worst.n && p.degradation.get() <= 1.02 + 1e-12 && p.simplified_worst.get() <= 1.5 &&
               p.connectivity.get() >= 0.99;
      }, true) << " |\n";
    }
  return s.str();
}

std::string simplifiedTable(const BatchRows& rows, const std::string& setting) {
  const Sweeps by = sweepsOf(rows, setting);
  std::ostringstream s;
  for (const auto& [sc, series] : by)
    for (const auto& [name, sweep] : series)
      for (const auto& [along, p] : sweep) {
        if (!p.simplified_degradation.n) continue;
        s << "| " << sc << " | " << name << " | " << along << " | " << fmt("%.2f", p.compression.get()) << " | "
          << fmt("%.1f%%", 100 * p.degradation.get()) << " | " << fmt("%.2f", p.worst.get()) << " | "
          << fmt("%.1f%%", 100 * p.simplified_degradation.get()) << " | " << fmt("%.2f", p.simplified_p95.get())
          << " | " << fmt("%.2f", p.simplified_worst.get()) << " | " << p.simplified_degradation.n << " |\n";
      }
  if (s.str().empty()) return {};
  return "\n### Simplified paths (" + setting +
         " setting): the paths as a user runs them\n\n"
         "Each query's path in the original and in the sparse roadmap simplified by OMPL's PathSimplifier "
         "(simplifyMax, the same seed in both; batch --simplify), averaged over the runs that have it, beside the "
         "raw figures (the paper's).\n\n"
         "| scenario | method | point | compression | path | worst | simplified path | simplified p95 | simplified "
         "worst | runs |\n|---|---|---|---|---|---|---|---|---|---|\n" +
         s.str();
}

// Table II: connectivity of the original and of RSEC (deg_sum, one drift bound) per setting.
std::string tableTwo(const BatchRows& rows, double drift) {
  const auto settings = settingsOf(rows);
  std::set<std::string> scenarios;
  std::map<std::pair<std::string, std::string>, std::pair<Mean, Mean>> m;
  for (const auto& [_, r] : rows) {
    const auto key = std::pair{r.original.setting, r.original.scenario};
    if (r.original_job()) m[key].first.add(r.original.connectivity), scenarios.insert(r.original.scenario);
    const auto p = r.paperRsec();
    if (p && p->heuristic == "deg_sum" && std::abs(p->drift - drift) < 1e-12) m[key].second.add(r.evaluation.connectivity);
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
