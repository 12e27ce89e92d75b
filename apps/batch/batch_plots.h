#pragma once
// The batch's figures, rendered by gnuplot as PNG and SVG in the manner of the
// paper's Figs. 5-7: compression against drift (RSEC) and against k
// (SPANNER), and per scenario a Pareto figure: average path length and worst
// query ratio against compression, one curve per method (JobRecord::series).
#include <string>

#include "batch/job_record.h"

namespace rsec::app {

bool haveGnuplot();
// Writes the figures of one setting into `dir`.
void plots(const BatchRows& rows, const std::string& dir, const std::string& setting);

}  // namespace rsec::app
