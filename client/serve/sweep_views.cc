#include "client/serve/sweep_views.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "client/analysis/cell_optima.h"
#include "client/analysis/fit_file.h"
#include "client/analysis/fits.h"
#include "client/commands.h"
#include "client/plot/figures.h"
#include "client/plot_cell_heatmaps.h"
#include "client/plot_curves.h"
#include "client/plot_fit_heatmaps.h"
#include "client/plot_sweep_data.h"
#include "core/model/sample_fields.h"

namespace hopsweep::serve {
namespace {

namespace fs = std::filesystem;
using analysis::CellOptimum;

// A cell column's text as JSON: null when unset, a number when it is one, else the text.
nlohmann::json NumberOrText(const std::string& text) {
  if (text.empty()) return nullptr;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() + text.size()) return v;
  return text;
}

TableView OptimaTable(const std::vector<CellOptimum>& optima) {
  TableView t;
  const std::vector<std::string> cell_columns = {"model", "m", "k", "L", "h", "b", "km", "ge", "r", "vmax"};
  t.columns = cell_columns;
  for (const char* c : {"theta0_grid_deg", "theta0_opt_deg", "ehat_min", "error_bound_deg", "on_edge",
                        "active_constraint", "points"}) {
    t.columns.emplace_back(c);
  }
  for (const CellOptimum& o : optima) {
    nlohmann::json row = nlohmann::json::array();
    for (const std::string& c : cell_columns) row.push_back(NumberOrText(o.cell.count(c) ? o.cell.at(c) : ""));
    row.push_back(o.theta0_grid_deg);
    row.push_back(o.theta0_opt_deg);
    row.push_back(o.ehat_min);
    row.push_back(o.error_bound_deg);
    row.push_back(o.on_edge);
    row.push_back(analysis::ActiveConstraint(o));
    row.push_back(o.points);
    t.rows.push_back(std::move(row));
  }
  return t;
}

// Whitespace-aligned table text (RowPrinter's table format) into a table; first line: header.
TableView ParseTextTable(const std::string& text) {
  TableView t;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::vector<std::string> cells{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    if (cells.empty()) continue;
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    nlohmann::json row = nlohmann::json::array();
    for (const std::string& c : cells) row.push_back(NumberOrText(c));
    t.rows.push_back(std::move(row));
  }
  return t;
}

// TODO(lead): use analysis::ErrorTable. Until then the errors come from the printing command:
// its JSON for the per-cell rows and its table text for the summary of s.
void AddErrors(SweepViews& v, const ViewInputs& in, const std::vector<CellOptimum>& optima) {
  client::AnalysisCommand c;
  c.sweep_id = in.sweep_id;
  c.db = in.db_path;
  c.format = "json";
  try {
    std::ostringstream json_text;
    client::RunErrors(c, optima, json_text);
    const nlohmann::ordered_json rows = nlohmann::ordered_json::parse(json_text.str());  // keeps column order
    for (const auto& row : rows) {
      if (v.errors.columns.empty()) {
        for (const auto& [key, value] : row.items()) v.errors.columns.push_back(key);
      }
      nlohmann::json cells = nlohmann::json::array();
      for (const std::string& col : v.errors.columns) cells.push_back(nlohmann::json::parse(row[col].dump()));
      v.errors.rows.push_back(std::move(cells));
    }
    std::set<std::string> heights;
    for (const CellOptimum& o : optima) heights.insert(o.cell.at("h"));
    c.format = "table";
    for (const std::string& by : heights.size() > 1 ? std::vector<std::string>{"", "h"} : std::vector<std::string>{""}) {
      c.by = by;
      std::ostringstream table;
      client::RunErrors(c, optima, table);
      const std::string text = table.str();
      const auto at = text.find("summary of s");
      if (at == std::string::npos) continue;
      v.error_summaries.push_back({"summary of s (%)" + (by.empty() ? "" : " by " + by),
                                   ParseTextTable(text.substr(text.find('\n', at) + 1))});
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

std::string ReadAndRemove(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  std::error_code ec;
  fs::remove(path, ec);
  return text;
}

// One figure as SVG text, or a note saying why it is not drawn.
template <typename Figure, typename Build>
PlotView Draw(const ViewInputs& in, std::string name, std::string kind, std::string caption, Build build) {
  PlotView view{std::move(name), std::move(kind), std::move(caption), "", ""};
  const std::string path = (fs::path(in.scratch_dir) / (in.sweep_id + "-" + view.name + ".svg")).string();
  try {
    const Figure figure = build();
    plot::Render(figure, path);
    view.svg = ReadAndRemove(path);
  } catch (const std::exception& e) {
    view.note = e.what();
  }
  return view;
}

client::PlotCommand PlotCommandFor(const ViewInputs& in, const std::string& kind) {
  client::PlotCommand c;
  c.sweep_id = in.sweep_id;
  c.db = in.db_path;
  c.kind = kind;
  return c;
}

// The correction surface of a sweep that has ended: RunFit writes the fit file, the plot code
// reads it back. TODO(lead): call the surface fit and its heatmaps on structs.
void AddSurface(SweepViews& v, const ViewInputs& in, const std::vector<CellOptimum>& optima) {
  if (!in.fit_surface) {
    v.notes.push_back("the correction surface is fitted once the sweep has ended");
    return;
  }
  client::AnalysisCommand c;
  c.sweep_id = in.sweep_id;
  c.db = in.db_path;
  c.fit_model = "surface";
  c.out = (fs::path(in.scratch_dir) / (in.sweep_id + "-surface-fit.json")).string();
  FitView view;
  view.name = "surface";
  try {
    std::ostringstream sink;
    client::RunFit(c, optima, sink);
    const analysis::FitFile file = analysis::ReadFitFile(c.out);
    std::error_code ec;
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
    client::PlotCommand p = PlotCommandFor(in, "surface");
    p.fit_path = c.out;
    v.plots.push_back(Draw<plot::Heatmap>(in, "surface-1", "surface", "fitted correction surface",
                                          [&] { return client::plotting::SurfaceHeatmap(p, file); }));
    p.kind = "residuals";
    v.plots.push_back(Draw<plot::Heatmap>(in, "residuals-1", "residuals", "residuals of the surface fit",
                                          [&] { return client::plotting::ResidualHeatmap(p, file); }));
    fs::remove(c.out, ec);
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

double Number(const store::ResultsStore::Cell& cell) {
  return cell && std::holds_alternative<double>(*cell) ? std::get<double>(*cell) : std::nan("");
}

// The samples of the cells some curve panel shows, in one read of the sweep.
// TODO(lead): client::plotting::LoadSweepData reads the optima again and every sample of the
// selected cells; this keeps the optima already computed and only the panels' cells.
std::map<std::string, std::vector<client::plotting::SamplePoint>> CurveSamples(
    store::ResultsStore& store, const std::string& sweep_id, const std::set<std::string>& cell_keys) {
  std::map<std::string, std::vector<client::plotting::SamplePoint>> samples;
  if (cell_keys.empty()) return samples;
  const std::vector<std::size_t> cell_index = analysis::CellColumnIndices();
  auto col = [](const char* name) { return store::ResultsStore::ColumnIndex(name); };
  const std::size_t theta = col("theta0_deg"), ehat = col("ehat"), status = col("status"),
                    feasible = col("feasible_stance"), v_peak = col("v_peak");
  store.Query(sweep_id, {}, [&](const std::vector<store::ResultsStore::Cell>& row) {
    const std::string key = analysis::CellKey(row, cell_index);
    if (!cell_keys.count(key)) return;
    const std::string s = analysis::CellText(row[status]);
    const auto parsed = model::ParseSampleStatus(s);
    samples[key].push_back({Number(row[theta]), Number(row[ehat]), Number(row[v_peak]),
                            parsed && model::HasGait(*parsed), s != "motor_saturates" && Number(row[feasible]) != 0.0});
  });
  for (auto& [key, points] : samples) {
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.theta_deg < b.theta_deg; });
  }
  return samples;
}

void AddPlots(SweepViews& v, store::ResultsStore& store, const ViewInputs& in, const std::vector<CellOptimum>& optima) {
  std::vector<PanelCell> cells;
  for (const CellOptimum& o : optima) cells.push_back({o.cell, o.motor_limited});
  const PanelPlan plan = PlanPanels(cells, analysis::CellColumns(), {"model", "touchdown", "integrator", "method"},
                                    in.panels);
  for (const std::string& note : plan.notes) v.notes.push_back(note);
  std::set<std::string> curve_cells;
  for (const PlotPanel& p : plan.panels) {
    if (p.kind != "curves" && p.kind != "motor") continue;
    for (std::size_t i : p.cells) curve_cells.insert(analysis::CellKey(optima[i]));
  }
  client::plotting::SweepData all;
  all.samples = CurveSamples(store, in.sweep_id, curve_cells);
  for (const PlotPanel& p : plan.panels) {
    client::plotting::SweepData data;
    for (std::size_t i : p.cells) {
      data.optima.push_back(optima[i]);
      const auto it = all.samples.find(analysis::CellKey(optima[i]));
      if (it != all.samples.end()) data.samples[it->first] = it->second;
    }
    client::PlotCommand c = PlotCommandFor(in, p.kind);
    c.x_axis = p.x_axis;
    c.y_axis = p.y_axis;
    if (p.kind == "curves" || p.kind == "motor") {
      v.plots.push_back(Draw<plot::LinePlot>(in, p.name, p.kind, p.caption,
                                             [&] { return client::plotting::CurvePlot(c, data, p.kind == "motor"); }));
    } else {
      v.plots.push_back(Draw<plot::Heatmap>(in, p.name, p.kind, p.caption,
                                            [&] { return client::plotting::CellHeatmap(c, data); }));
    }
  }
}

}  // namespace

std::size_t SweepViews::Bytes() const {
  std::size_t bytes = sizeof(*this) + optima.rows.dump().size() + errors.rows.dump().size();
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
  v.optima = OptimaTable(optima);
  if (optima.empty()) {
    v.notes.push_back("no cell with a gait yet: no optima, errors, fits or plots");
  } else {
    AddErrors(v, in, optima);
    AddPlots(v, store, in, optima);
    AddFits(v, in, optima);  // after the plots: the surface's two figures come last
  }
  v.computed_at_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  v.compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return v;
}

}  // namespace hopsweep::serve
