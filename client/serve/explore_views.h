#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "client/analysis/cell_optima.h"
#include "client/plot/sweep_data.h"
#include "client/serve/sweep_views.h"

// The data of the dashboard's interactive plots (assets/explore.js): one row per cell with
// what its heatmaps show, and a cell's e_hat curve thinned to a bounded number of points.
// Pure: optima and samples in, JSON out.

namespace hopsweep::serve {

// A cell column's value as the tables show it: the number, the text of a text column, or null.
nlohmann::json CellJson(const analysis::CellOptimum& o, const std::string& column);

// Columns cell_id, then the cell columns that vary (text or numbers), then theta0_opt_deg,
// ehat_min, s_eq41 (%, null where Eq. 41 does not apply), stable_premium_pct and
// theta0_stable_from_deg (null where the cell has none). varying: those cell columns.
struct CellsView {
  TableView table;
  std::vector<std::string> varying;
};
CellsView BuildCellsView(const std::vector<analysis::CellOptimum>& optima);

// One cell's curve: its gait points in theta0 order thinned by ThinCurve on e_hat; each point
// [theta0_deg, ehat, lambda or null, motor_feasible]. stored = its gait points before thinning.
nlohmann::ordered_json CurveJson(std::int64_t cell_id, const std::vector<plot::SamplePoint>& samples,
                                 std::size_t max_points);

}  // namespace hopsweep::serve
