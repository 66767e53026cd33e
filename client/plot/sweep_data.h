#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "client/analysis/cell_optima.h"
#include "core/store/results_store.h"

// A figure's view of a stored sweep: the cells --where selects, with their optima and their
// samples along theta0, as the curve and cell-heatmap figures take them.

namespace hopsweep::plot {

struct SamplePoint {
  double theta_deg, ehat, v_peak;  // deg, J/m, V
  bool gait, motor_feasible;
  // lambda of the apex return map; NaN where none was computed (no gait, or stability off).
  double eigenvalue = std::numeric_limits<double>::quiet_NaN();
};

struct SweepData {
  std::vector<analysis::CellOptimum> optima;                 // in listing order
  std::map<std::int64_t, std::vector<SamplePoint>> samples;  // by cell id, ascending theta0
};

// The cells of the stored sweep with a sample matching the --where filter `where` and a gait.
// Throws store::FilterError for a bad filter, PlotError when no such cell is left.
SweepData LoadSweepData(store::ResultsStore& store, const std::string& sweep_id, const std::string& where);

// The stored points of the sweep's cells `cells` (cells.id; nullopt: every cell), by cell id,
// ascending theta0.
std::map<std::int64_t, std::vector<SamplePoint>> ReadSamples(
    store::ResultsStore& store, const std::string& sweep_id,
    const std::optional<std::vector<std::int64_t>>& cells = std::nullopt);

// The optima (all samples of a cell decide its optimum) of the cells `samples` has, with them.
SweepData Join(const std::vector<analysis::CellOptimum>& optima,
               std::map<std::int64_t, std::vector<SamplePoint>> samples);

// The cells of `data` that `keep` accepts, with their samples; the caller says what an empty
// selection means.
SweepData SelectCells(const SweepData& data, const std::function<bool(const analysis::CellOptimum&)>& keep);

// The samples of one of the data's cells.
const std::vector<SamplePoint>& SamplesOf(const SweepData& data, const analysis::CellOptimum& optimum);

// A numeric cell column of an optimum ("b", "vmax", ...); NaN when the column is empty.
double AxisValue(const analysis::CellOptimum& optimum, const std::string& axis);

// Cell columns taking more than one value over the cells, in analysis::CellColumns() order.
std::vector<std::string> VaryingColumns(const std::vector<analysis::CellOptimum>& optima);

}  // namespace hopsweep::plot
