#include "client/serve/sweep_views.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>
#include <sstream>

#include "client/analysis/cell_columns.h"
#include "client/analysis/cell_optima.h"
#include "client/analysis/error_table.h"
#include "client/analysis/fit_file.h"
#include "client/analysis/fit_run.h"
#include "client/analysis/fits.h"
#include "client/analysis/error_rows.h"
#include "client/plot/cell_heatmaps.h"
#include "client/plot/curves.h"
#include "client/plot/figure_request.h"
#include "client/plot/figures.h"
#include "client/plot/fit_heatmaps.h"
#include "client/plot/render.h"
#include "client/plot/sweep_data.h"
#include "client/serve/explore_views.h"
#include "core/spec/sweep_spec.h"

namespace hopsweep::serve {
namespace {

using analysis::CellOptimum;

// "4 of 11 points" for a cell whose theta0 line is not all stored yet (a running sweep's), whose
// optimum and errors would be provisional; none for a complete one. `expected`: the spec's
// theta0 values per cell (0 when unknown: every cell is taken as complete).
std::optional<std::string> Incomplete(const CellOptimum& o, std::uint64_t expected) {
  if (static_cast<std::uint64_t>(o.stored_points) >= expected) return std::nullopt;
  return std::to_string(o.stored_points) + " of " + std::to_string(expected) + " points";
}

std::uint64_t Theta0Points(const store::SweepRow& sweep) {
  try {
    return spec::Theta0Count(spec::ParseSpec(sweep.spec_text, "the stored spec", {}));
  } catch (const std::exception&) {
    return 0;  // a spec this build no longer reads: its cells cannot be checked
  }
}

// A row's cells from `first` on say that the cell is incomplete instead of a provisional value.
void MarkIncomplete(nlohmann::json& row, std::size_t first, std::size_t columns, const std::string& text) {
  row.erase(row.begin() + static_cast<std::ptrdiff_t>(std::min(first, row.size())), row.end());
  while (row.size() < columns) row.push_back(text);
}

TableView OptimaTable(const std::vector<CellOptimum>& optima, std::uint64_t expected) {
  TableView t;
  const std::vector<std::string> cell_columns = {"model", "m", "k", "L", "h", "b", "km", "ge", "r", "vmax"};
  t.columns = cell_columns;
  for (const char* c : {"theta0_grid_deg", "theta0_opt_deg", "ehat_min", "error_bound_deg", "on_edge",
                        "active_constraint", "points"}) {
    t.columns.emplace_back(c);
  }
  for (const CellOptimum& o : optima) {
    nlohmann::json row = nlohmann::json::array();
    for (const std::string& c : cell_columns) row.push_back(CellJson(o, c));
    row.push_back(o.theta0_grid_deg);
    row.push_back(o.theta0_opt_deg);
    row.push_back(o.ehat_min);
    row.push_back(o.error_bound_deg);
    row.push_back(o.on_edge);
    row.push_back(analysis::ActiveConstraint(o));
    row.push_back(o.points);
    if (const auto text = Incomplete(o, expected)) MarkIncomplete(row, cell_columns.size(), t.columns.size(), *text);
    t.rows.push_back(std::move(row));
  }
  return t;
}

// A row of ErrorRow or SummaryRow (cells in their columns' order) as a table's row.
nlohmann::json RowCells(const nlohmann::ordered_json& row) { return nlohmann::json::parse(row.dump()); }

// Table 1 of the paper for every cell, and its summary over all cells and (several apex
// heights) per height: analysis::ComputeErrors, as `hopsweep errors` prints it. Only complete
// cells are in the errors and their summaries; an incomplete one's row says how far it is.
void AddErrors(SweepViews& v, const std::vector<CellOptimum>& optima, std::uint64_t expected) {
  try {
    std::vector<CellOptimum> complete;
    for (const CellOptimum& o : optima) {
      if (!Incomplete(o, expected)) complete.push_back(o);
    }
    const analysis::ErrorTable table = analysis::ComputeErrors(complete, "");
    v.errors.columns = analysis::ErrorColumns(table);
    // The cell's own columns (model .. vmax) come before its optimum's.
    const std::size_t cell_columns = static_cast<std::size_t>(
        std::find(v.errors.columns.begin(), v.errors.columns.end(), "theta0_opt_deg") - v.errors.columns.begin());
    std::size_t next = 0;
    for (const CellOptimum& o : optima) {
      if (const auto text = Incomplete(o, expected)) {
        nlohmann::json row = RowCells(analysis::ErrorRow(analysis::ComputeErrors({o}, ""), {o}, 0));
        MarkIncomplete(row, cell_columns, v.errors.columns.size(), *text);
        v.errors.rows.push_back(std::move(row));
      } else {
        v.errors.rows.push_back(RowCells(analysis::ErrorRow(table, complete, next++)));
      }
    }
    if (complete.empty()) {
      v.notes.push_back("the summaries of s wait for a complete cell: none of the " + std::to_string(optima.size()) +
                        " cells so far has its whole theta0 line stored");
      return;
    }
    const std::string over = complete.size() < optima.size()
                                 ? " over the " + std::to_string(complete.size()) + " complete cells of " +
                                       std::to_string(optima.size())
                                 : "";
    std::set<std::string> heights;
    for (const CellOptimum& o : complete) heights.insert(analysis::CellText(o, "h"));
    for (const std::string& by : heights.size() > 1 ? std::vector<std::string>{"", "h"} : std::vector<std::string>{""}) {
      const analysis::ErrorTable grouped = by.empty() ? table : analysis::ComputeErrors(complete, by);
      TitledTable summary{"summary of s (%)" + (by.empty() ? "" : " by " + by) + over, {}};
      summary.table.columns = analysis::SummaryColumns(grouped);
      for (const analysis::ErrorGroup& g : grouped.groups) summary.table.rows.push_back(RowCells(analysis::SummaryRow(g)));
      if (!summary.table.rows.empty()) v.error_summaries.push_back(std::move(summary));
    }
  } catch (const std::exception& e) {
    v.notes.push_back(std::string("errors not computed: ") + e.what());
  }
}

FitView FitOf(const std::string& name, const analysis::Fit& fit) {
  FitView f;
  f.name = name;
  f.coefficients.columns = {"coefficient", "value", "stderr"};
  for (std::size_t j = 0; j < fit.names.size(); ++j) {
    f.coefficients.rows.push_back({fit.names[j], fit.values[j], fit.stderrs[j]});
  }
  f.summary = {{"observations", fit.observations},
               {"rms_relative_residual", fit.rms_relative_residual},
               {"max_abs_relative_residual", fit.max_abs_relative_residual},
               {"dropped_terms", fit.dropped}};
  return f;
}

// One figure as SVG text, or a note saying why it is not drawn.
template <typename Figure, typename Build>
PlotView Draw(std::string name, std::string kind, std::string caption, Build build) {
  PlotView view{std::move(name), std::move(kind), std::move(caption), "", ""};
  try {
    const Figure figure = build();
    view.svg = plot::RenderBytes(figure, plot::Device::kSvg);
  } catch (const std::exception& e) {
    view.note = e.what();
  }
  return view;
}

plot::FigureRequest RequestFor(const ViewInputs& in, plot::FigureKind kind) {
  plot::FigureRequest r;
  r.sweep_id = in.sweep_id;
  r.kind = kind;
  return r;
}

// The correction surface of a sweep that has ended (`hopsweep fit --model surface`), and its
// two heatmaps drawn from the fit file it would write.
void AddSurface(SweepViews& v, const ViewInputs& in, const std::vector<CellOptimum>& optima) {
  if (!in.fit_surface) {
    v.notes.push_back("the correction surface is fitted once the sweep has ended");
    return;
  }
  analysis::FitOptions options;
  options.sweep_id = in.sweep_id;
  options.database = in.db_path;
  options.model = analysis::FitModel::kSurface;
  FitView view;
  view.name = "surface";
  try {
    const analysis::FitFile file = analysis::FitSurface(options, optima).file;
    view.coefficients.columns = {"coefficient", "value", "stderr"};
    // The scalars of the fit file; its per-node values and per-cell residuals are the plots.
    const nlohmann::ordered_json json = analysis::ToJson(file);
    view.summary = nlohmann::ordered_json::object();
    for (const auto& [key, value] : json.items()) {
      if (value.is_primitive()) view.summary[key] = value;
    }
    if (json.contains("surface")) {
      for (const auto& [key, value] : json["surface"].items()) {
        if (value.is_primitive()) view.summary["surface." + key] = value;
      }
    }
    plot::FigureRequest r = RequestFor(in, plot::FigureKind::kSurface);
    r.fit_path = "the dashboard's surface fit";
    v.plots.push_back(Draw<plot::Heatmap>("surface-1", "surface", "fitted correction surface",
                                          [&] { return plot::SurfaceHeatmap(r, file); }));
    r.kind = plot::FigureKind::kResiduals;
    v.plots.push_back(Draw<plot::Heatmap>("residuals-1", "residuals", "residuals of the surface fit",
                                          [&] { return plot::ResidualHeatmap(r, file); }));
  } catch (const std::exception& e) {
    view.note = e.what();
  }
  v.fits.push_back(std::move(view));
}

void AddFits(SweepViews& v, const ViewInputs& in, const std::vector<CellOptimum>& optima) {
  const std::vector<analysis::FitPoint> points = analysis::FitPointsOf(optima);
  auto solver = analysis::LeastSquaresSolver::Create(analysis::LeastSquaresSolver::Kind::kSuiteSparseQR);
  for (const auto& [name, fitter] : {std::pair{"global", &analysis::FitGlobalFactor},
                                     std::pair{"powerlaw", &analysis::FitPowerLaw}}) {
    try {
      v.fits.push_back(FitOf(name, fitter(points, *solver)));
    } catch (const std::exception& e) {
      FitView failed;
      failed.name = name;
      failed.note = e.what();
      v.fits.push_back(std::move(failed));
    }
  }
  AddSurface(v, in, optima);
}

void AddPlots(SweepViews& v, store::ResultsStore& store, const ViewInputs& in, const std::vector<CellOptimum>& optima) {
  std::vector<PanelCell> cells;
  for (const CellOptimum& o : optima) {
    PanelCell cell{{}, o.motor_limited};
    for (const std::string& column : analysis::CellColumns()) cell.values[column] = analysis::CellText(o, column);
    cells.push_back(std::move(cell));
  }
  const PanelPlan plan = PlanPanels(cells, analysis::CellColumns(), {"model", "touchdown", "integrator", "method"},
                                    in.panels);
  for (const std::string& note : plan.notes) v.notes.push_back(note);
  // The samples of the cells some curve panel shows, in one read of the sweep.
  std::set<std::int64_t> curve_cells;
  for (const PlotPanel& p : plan.panels) {
    if (p.kind != plot::FigureKind::kCurves && p.kind != plot::FigureKind::kMotor) continue;
    for (std::size_t i : p.cells) curve_cells.insert(optima[i].cell_id);
  }
  std::map<std::int64_t, std::vector<plot::SamplePoint>> samples;
  if (!curve_cells.empty()) {
    samples = plot::ReadSamples(store, in.sweep_id, std::vector<std::int64_t>(curve_cells.begin(), curve_cells.end()));
  }
  for (const PlotPanel& p : plan.panels) {
    plot::SweepData data;
    for (std::size_t i : p.cells) {
      data.optima.push_back(optima[i]);
      const auto it = samples.find(optima[i].cell_id);
      data.samples[optima[i].cell_id] = it != samples.end() ? it->second : std::vector<plot::SamplePoint>{};
    }
    plot::FigureRequest r = RequestFor(in, p.kind);
    r.x_axis = p.x_axis;
    r.y_axis = p.y_axis;
    for (const auto& [column, value] : p.fixed) r.panel_columns.push_back(column);
    const std::string kind(plot::Name(p.kind));
    if (p.kind == plot::FigureKind::kCurves || p.kind == plot::FigureKind::kMotor) {
      v.plots.push_back(Draw<plot::LinePlot>(p.name, kind, p.caption, [&] { return plot::CurvePlot(r, data); }));
    } else {
      v.plots.push_back(Draw<plot::Heatmap>(p.name, kind, p.caption, [&] { return plot::CellHeatmap(r, data); }));
    }
  }
}

}  // namespace

std::size_t SweepViews::Bytes() const {
  std::size_t bytes = sizeof(*this) + optima.rows.dump().size() + errors.rows.dump().size() + cells.rows.dump().size();
  for (const auto& s : error_summaries) bytes += s.table.rows.dump().size();
  for (const auto& f : fits) bytes += f.summary.dump().size() + f.coefficients.rows.dump().size();
  for (const auto& p : plots) bytes += p.svg.size() + p.caption.size() + p.note.size();
  return bytes;
}

SweepViews BuildSweepViews(store::ResultsStore& store, const ViewInputs& in) {
  const auto start = std::chrono::steady_clock::now();
  SweepViews v;
  v.sweep_id = in.sweep_id;
  const std::optional<store::SweepRow> sweep = store.Sweep(in.sweep_id);
  if (!sweep) throw store::StoreError("unknown sweep id " + in.sweep_id);
  v.state = sweep->state;
  v.done = store.Counts(in.sweep_id).done;
  const std::vector<CellOptimum> optima = analysis::CellOptima(store, in.sweep_id);
  const std::uint64_t expected = Theta0Points(*sweep);
  v.optima = OptimaTable(optima, expected);
  if (optima.empty()) {
    v.notes.push_back("no cell with a gait yet: no optima, errors, fits or plots");
  } else {
    AddErrors(v, optima, expected);
    CellsView cells = BuildCellsView(optima);
    v.cells = std::move(cells.table);
    v.varying = std::move(cells.varying);
    AddPlots(v, store, in, optima);
    AddFits(v, in, optima);  // after the plots: the surface's two figures come last
  }
  v.computed_at_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  v.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return v;
}

}  // namespace hopsweep::serve
