#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "client/plot/figure_request.h"

// Which figures the dashboard draws for a sweep's cells, as `hopsweep report` draws them but
// split into panels: a heatmap over the first two numeric cell axes that vary, one panel per
// value of the other varying columns; e_hat curves along the first varying axis, one panel per
// value of the rest. Panels are capped per kind (each costs a render), and the notes say what
// was left out. Pure: cells in, panels out.

namespace hopsweep::serve {

struct PanelCell {
  std::map<std::string, std::string> values;  // cell column -> value as text ("" = unset)
  bool motor_limited = false;                 // a voltage limit applies (the motor figure)
};

struct PlotPanel {
  plot::FigureKind kind = plot::FigureKind::kCurves;      // curves | motor | optimum | errors
  std::string name;      // in URLs: KIND-N (Name(kind)), N from 1
  std::string x_axis, y_axis;                              // heatmaps
  std::vector<std::pair<std::string, std::string>> fixed;  // columns this panel holds at one value
  std::string caption;
  std::vector<std::size_t> cells;                          // indices into the cells given
};

struct PanelPlan {
  std::vector<PlotPanel> panels;
  std::vector<std::string> notes;
};

struct PanelLimits {
  std::size_t max_panels_per_kind = 4;
  std::size_t max_curves = 16;  // as `hopsweep plot curves`: a larger legend is unreadable
};

// columns: the cell columns in their display order; text_columns: those that are not numbers.
PanelPlan PlanPanels(const std::vector<PanelCell>& cells, const std::vector<std::string>& columns,
                     const std::vector<std::string>& text_columns, const PanelLimits& limits);

}  // namespace hopsweep::serve
