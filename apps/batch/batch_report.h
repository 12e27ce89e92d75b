#pragma once
// The batch's outputs, rebuilt from every job result under the output
// directory: results.jsonl and results.csv per setting, tables.md in the
// layout of the paper's Tables I and II, and gnuplot figures (PNG and SVG)
// in the manner of its Figs. 5-7.
#include <string>

#include "rsec/core/evaluation/evaluation.h"

namespace rsec::app {

struct ReportFiles {
  std::size_t rows = 0;
  std::size_t skipped = 0;  // job files that could not be read
  bool plotted = false;
};

// `table2_drift`: the RSEC drift bound whose connectivity Table II shows.
// `protocol`: whose path figures the tables and plots show; the joined
// protocol's are tables.md and plots/, another's tables-NAME.md and plots-NAME/.
ReportFiles writeBatchReport(const std::string& out_dir, double table2_drift,
                             QueryProtocol protocol = QueryProtocol::Joined);

}  // namespace rsec::app
