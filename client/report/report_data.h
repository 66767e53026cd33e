#pragma once

#include <string>
#include <vector>

#include "client/analysis/cell_optima.h"
#include "client/plot/sweep_data.h"
#include "core/store/results_store.h"

// What `hopsweep report` is drawn from, read from the results database once: the sweep, its
// counts, the cell optima and every cell's samples. Tables, fits and figures are all made from
// these.

namespace hopsweep::client::report {

struct ReportData {
  store::SweepRow sweep;
  store::SweepCounts counts;
  std::vector<analysis::CellOptimum> optima;
  plot::SweepData cells;  // the optima with their samples along theta0
};

// Throws UserError for an unknown sweep.
ReportData LoadReportData(store::ResultsStore& store, const std::string& db, const std::string& sweep_id);

}  // namespace hopsweep::client::report
