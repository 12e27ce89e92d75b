#pragma once
// What the batch adds to a method of the registry (rsec/sparsify/registry.h):
// the sweep of its parameters, the name of its curve in the tables and
// plots, and its cost model. A method without an entry here runs once per
// run at its defaults, as a curve of its own name.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rsec/sparsify/registry.h"

namespace rsec::app {

using sparsify::Method;
using sparsify::methodNamed;
using sparsify::methodNames;
using sparsify::methods;
using sparsify::Settings;

// One axis of a method's sweep: a parameter that takes each of a batch
// option's values in turn (a batch runs every combination of its axes).
struct Axis {
  std::string param;                  // the method's parameter it sets
  std::string option;                 // the batch option, e.g. "drifts" (--drifts)
  std::vector<std::string> values;    // the option's default (empty: the parameter keeps its default)
  std::string help;                   // the option's help
  std::optional<std::string> id;      // its part of a job id: "-" + prefix + value ("d" -> -d0.04); nothing: none
  std::optional<std::string> series;  // its part of the series name: " " + prefix + value ("k=" -> " k=2")
  bool along = false;                 // the curve's variable (drift, k, delta)
  bool omit_default = false;          // no id or series part while it has the parameter's default
};

// What a method's cost model knows of the roadmap it will run on.
struct CostInputs {
  double vertices = 0, k = 0;
  double generate_checks = 0;  // the estimated collision checks of building it by PRM*
};

struct BatchMethod {
  std::vector<Axis> sweep;
  std::string series;  // the curve's name (empty: the method's)
  // Its estimated collision checks (none: negligible).
  std::function<double(const Settings&, const CostInputs&)> cost = {};
};

const BatchMethod& batchMethod(const Method& m);
// Its curve ("hybrid k=2 deg_sum"), and where along it a result lies.
std::string seriesOf(const Settings& s);
double alongOf(const Settings& s);
double costOf(const Settings& s, const CostInputs& in);

// The paper's RSEC, the one Table I, Table II and the drift plots show:
// rsec's curve with nothing set but its heuristic and drift.
struct PaperRsecPoint {
  std::string heuristic;
  double drift;
};
std::optional<PaperRsecPoint> paperRsecPoint(const Settings& s);
// The paper's SPANNER (its table and plot): its k.
std::optional<double> paperSpannerK(const Settings& s);

}  // namespace rsec::app
