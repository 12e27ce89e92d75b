#pragma once
// The batch's text outputs: the CSV of all rows and Markdown tables in the
// layout of the paper's Table I (per setting and heuristic), a SPANNER sweep
// table, the methods compared at bounded path length, and Table II
// (connectivity, every setting side by side).
#include <string>

#include "batch/job_record.h"

namespace rsec::app {

std::string csv(const BatchRows& rows);
std::string tableOne(const BatchRows& rows, const std::string& setting, const std::string& heuristic);
std::string spannerTable(const BatchRows& rows, const std::string& setting);
// Per scenario and method (JobRecord::series), the best compression each
// reaches at <= 101, 102 and 105 % average path length, and at the goal of
// <= 102 %, worst query <= 1.5 and connectivity >= 99 %.
std::string methodsTable(const BatchRows& rows, const std::string& setting);
// Every sweep point with simplified comparisons (batch --simplify): raw and
// simplified path length, simplified 95th percentile and worst; empty without.
std::string simplifiedTable(const BatchRows& rows, const std::string& setting);
// `drift`: the RSEC (deg_sum) drift bound whose connectivity is shown.
std::string tableTwo(const BatchRows& rows, double drift);

}  // namespace rsec::app
