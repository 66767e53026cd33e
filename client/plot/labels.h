#pragma once

#include <string>
#include <utility>
#include <vector>

#include "client/analysis/cell_optima.h"

// The words on `hopsweep plot`'s figures: numbers, axis labels (SI units, PLplot escapes) and the
// cell parameters named in legends and subtitles, all from the parameter table
// (core/model/param_fields.h).

namespace hopsweep::plot {

// One number through a printf format ("%.2f°").
std::string FormatNumber(const char* format, double value);

// Cell columns that can be heatmap axes, with their axis labels (SI units), in default order.
const std::vector<std::pair<std::string, std::string>>& NumericAxes();

// The axis label of a column; the name itself for a column NumericAxes() does not list.
std::string AxisLabel(const std::string& name);

// Columns holding text, not numbers: quoted in a --where example, named without a unit.
bool IsTextColumn(const std::string& column);

// A legend entry for a cell: its values of the `varying` columns ("h = 0.57 m, model full").
std::string CellLabel(const analysis::CellOptimum& optimum, const std::vector<std::string>& varying);

// The robot parameters a subtitle names: model, m, k, L and h.
const std::vector<std::string>& SubtitleColumns();

// For a subtitle: the SubtitleColumns() (and with `motor`, g_e and V_max) not in `varying`.
std::string SharedParams(const analysis::CellOptimum& optimum, const std::vector<std::string>& varying,
                         bool motor = false);

// For a panel's subtitle: the values of the `panel` columns that SharedParams(o, exclude, motor)
// does not name, none of them in `exclude` ("g_e = 50 rad/m, unlimited motor").
std::string PanelParams(const analysis::CellOptimum& optimum, const std::vector<std::string>& panel,
                        const std::vector<std::string>& exclude, bool motor = false);

}  // namespace hopsweep::plot
