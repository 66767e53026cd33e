#include "client/report/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <set>

#include "client/output/html_escape.h"
#include "client/plot/cell_heatmaps.h"
#include "client/plot/curves.h"
#include "client/plot/figure_csv.h"
#include "client/plot/fit_heatmaps.h"
#include "client/plot/render.h"
#include "client/plot/sweep_data.h"
#include "client/report/html.h"
#include "core/model/user_error.h"

namespace hopsweep::client::report {
namespace {

using plot::FigureKind;

std::string Text(const nlohmann::ordered_json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// "h = 0.57 m, ge = 50 rad/m, unlimited motor": a panel's fixed values, for its caption.
std::string PlainLabel(const analysis::CellOptimum& o, const std::vector<std::string>& columns) {
  std::string label;
  for (const std::string& column : columns) {
    const model::ParamField& field = *analysis::FindCellField(column);
    const std::string value = analysis::CellText(o, field);
    std::string text = column + " = " + value + (field.unit.empty() ? "" : " " + std::string(field.unit));
    if (field.type == model::ParamType::kText) text = column + " " + value;
    if (column == "vmax" && value.empty()) text = "unlimited motor";
    label += (label.empty() ? "" : ", ") + text;
  }
  return label;
}

// The cells split by their values of `columns`: one group per combination of values, in the
// order of the groups' first cells.
std::vector<plot::SweepData> SplitBy(const plot::SweepData& cells, const std::vector<std::string>& columns) {
  std::vector<std::vector<std::string>> keys;
  std::vector<plot::SweepData> groups;
  for (const analysis::CellOptimum& o : cells.optima) {
    std::vector<std::string> key;
    for (const std::string& column : columns) key.push_back(analysis::CellText(o, column));
    const auto it = std::find(keys.begin(), keys.end(), key);
    const std::size_t g = static_cast<std::size_t>(it - keys.begin());
    if (it == keys.end()) {
      keys.push_back(key);
      groups.emplace_back();
    }
    groups[g].optima.push_back(o);
    groups[g].samples[o.cell_id] = plot::SamplesOf(cells, o);
  }
  return groups;
}

std::string Joined(const std::vector<std::string>& figures) {
  std::string html;
  for (const std::string& f : figures) html += f;
  return html;
}

// The fewest columns whose values split the cells into groups of at most plot::kMaxCurves: the
// varying column that does it with the fewest groups, else all of them but the first.
std::vector<std::string> CurveSplit(const plot::SweepData& cells) {
  const std::vector<std::string> varying = plot::VaryingColumns(cells.optima);
  const auto fits = [](const std::vector<plot::SweepData>& groups) {
    return std::all_of(groups.begin(), groups.end(), [](const plot::SweepData& g) { return g.optima.size() <= plot::kMaxCurves; });
  };
  // The paper's Fig. 3: one plot per apex height, one line per cell (the model is split above).
  if (std::find(varying.begin(), varying.end(), "h") != varying.end() && fits(SplitBy(cells, {"h"}))) return {"h"};
  if (cells.optima.size() <= plot::kMaxCurves) return {};
  std::vector<std::string> best;
  std::size_t best_groups = SIZE_MAX;
  for (const std::string& column : varying) {
    const std::vector<plot::SweepData> groups = SplitBy(cells, {column});
    if (fits(groups) && groups.size() < best_groups) {
      best = {column};
      best_groups = groups.size();
    }
  }
  if (best.empty() && varying.size() > 1) best.assign(varying.begin() + 1, varying.end());
  return best;
}

// e_hat curves (or the motor plot), one figure per group when the cells are more than one
// figure's legend can name.
std::string CurveFigures(const std::string& sweep_id, FigureKind kind, const plot::SweepData& cells,
                         const std::string& caption, FigureEmbedder& figures) {
  const std::vector<std::string> split = CurveSplit(cells);
  std::vector<std::string> drawn;
  for (const plot::SweepData& group : SplitBy(cells, split)) {
    // The motor plot is about cells with a voltage limit: an apex height without one has none.
    if (kind == FigureKind::kMotor && std::none_of(group.optima.begin(), group.optima.end(),
                                                   [](const analysis::CellOptimum& o) { return o.motor_limited; })) {
      continue;
    }
    const plot::FigureRequest request{sweep_id, kind, "", "", "", split};
    const std::string panel = split.empty() ? "" : ": " + PlainLabel(group.optima[0], split);
    drawn.push_back(figures.Embed(request, [&]() -> FigureEmbedder::Built { return plot::CurvePlot(request, group); },
                                  caption + panel));
  }
  return Joined(drawn);
}

std::string ValueHeader(FigureKind kind) {
  if (kind == FigureKind::kOptimum) return "theta0,opt (deg)";
  if (kind == FigureKind::kPremium) return "stable premium (%)";
  return "s of Eq. (41) (%)";
}

// An optimum or error heatmap over the two axes that vary first; one per combination of the
// values of the other columns that vary, but a combination with one cell is a row of one table
// of values (a one-cell heatmap is a square of one colour).
std::string HeatmapFigures(const std::string& sweep_id, FigureKind kind, const plot::SweepData& cells,
                           const std::string& caption, FigureEmbedder& figures) {
  plot::FigureRequest request{sweep_id, kind, "", "", "", {}};
  try {
    std::tie(request.x_axis, request.y_axis) = plot::CellHeatmapAxes(request, cells);
  } catch (const UserError& e) {
    return Note(caption + ": not drawn: " + e.what());
  }
  for (const std::string& column : plot::VaryingColumns(cells.optima)) {
    if (column != request.x_axis && column != request.y_axis) request.panel_columns.push_back(column);
  }
  std::vector<std::string> drawn, without_stable_gait;
  std::vector<Row> single;  // a panel of one cell is a value, not a heatmap
  for (const plot::SweepData& group : SplitBy(cells, request.panel_columns)) {
    const std::string label = request.panel_columns.empty() ? "" : PlainLabel(group.optima[0], request.panel_columns);
    if (group.optima.size() == 1) {
      const analysis::CellOptimum& o = group.optima[0];
      const double v = plot::CellHeatmapValue(kind, o);
      single.push_back({label, PlainLabel(o, {request.x_axis, request.y_axis}),
                        std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json("none")});
      continue;
    }
    // A premium needs a self-stable gait: a panel with none in any cell has nothing to show,
    // which is a result (said once below), not a figure that failed.
    if (kind == FigureKind::kPremium &&
        std::none_of(group.optima.begin(), group.optima.end(),
                     [](const analysis::CellOptimum& o) { return o.stable_premium_pct.has_value(); })) {
      without_stable_gait.push_back(label);
      continue;
    }
    drawn.push_back(figures.Embed(request, [&]() -> FigureEmbedder::Built { return plot::CellHeatmap(request, group); },
                                  caption + (label.empty() ? "" : ": " + label)));
  }
  if (!single.empty()) {
    drawn.push_back("<p class=\"single-cells\">" + EscapeHtml(caption) + ", panels of one cell:</p>" +
                    HtmlTable({"panel", "cell", ValueHeader(kind)}, single));
  }
  if (!without_stable_gait.empty()) {
    std::string list;
    for (const std::string& l : without_stable_gait) list += (list.empty() ? "" : "; ") + l;
    drawn.push_back(Note(caption + ": no cell has a self-stable gait in its grid at " + list));
  }
  return Joined(drawn);
}

}  // namespace

std::string FigureEmbedder::Embed(const plot::FigureRequest& request, const std::function<Built()>& build,
                                  const std::string& caption) {
  const int number = count_++;
  std::string png, links;
  try {
    const Built figure = build();
    png = std::visit([&](const auto& f) { return plot::RenderFigureBytes(request, f, plot::Device::kPng); }, figure);
    links = Downloads(request, figure, number);
  } catch (const UserError& e) {
    return Note(caption + ": not drawn: " + e.what());
  }
  return Figure(png, caption) + links;
}

std::string FigureEmbedder::Downloads(const plot::FigureRequest& request, const Built& figure, int number) {
  if (downloads_.empty()) return "";
  char name[32];
  std::snprintf(name, sizeof name, "fig%02d", number);
  const std::filesystem::path dir = downloads_ / "figures";
  std::filesystem::create_directories(dir);
  const std::string base = std::string("figures/") + name;
  // The SVG is the embedded PNG's drawing: the same figure through the same RenderFigureBytes ->
  // RenderBytes (line_plot.cc, heatmap.cc; the legend's spot from legend_place.h), only on the
  // svgcairo device instead of pngcairo. report_browser_test checks the legends on these SVGs.
  std::visit([&](const auto& f) {
    std::ofstream(dir / (std::string(name) + ".svg"), std::ios::binary)
        << plot::RenderFigureBytes(request, f, plot::Device::kSvg);
    std::ofstream(dir / (std::string(name) + ".csv"), std::ios::binary) << plot::FigureCsv(f);
  }, figure);
  return "<p class=\"downloads\"><a href=\"" + base + ".svg\">SVG</a> · <a href=\"" + base + ".csv\">data (CSV)</a></p>\n";
}

std::string PlotsSection(const ReportData& data, FigureEmbedder& figures) {
  std::set<std::string> models;
  bool motor = false;
  for (const auto& o : data.optima) {
    models.insert(analysis::ModelName(o));
    motor = motor || o.motor_limited;
  }
  std::string html = Heading(2, "Plots");
  for (const std::string& m : models) {
    // Every figure is drawn per physics model: the models' curves would overlay, and a heatmap
    // over cells needs the other columns fixed.
    const plot::SweepData cells =
        models.size() > 1 ? plot::SelectCells(data.cells, [&](const analysis::CellOptimum& o) { return analysis::ModelName(o) == m; })
                          : data.cells;
    const std::string tag = models.size() > 1 ? " (model " + m + ")" : "";
    html += CurveFigures(data.sweep.id, FigureKind::kCurves, cells, "e_hat vs theta0 per cell, optimum marked" + tag, figures);
    if (motor) {
      html += CurveFigures(data.sweep.id, FigureKind::kMotor, cells, "motor-limited optimum, infeasible region shaded" + tag, figures);
    }
    html += HeatmapFigures(data.sweep.id, FigureKind::kOptimum, cells, "theta0,opt over two cell axes with Eq. (41) contours" + tag, figures);
    html += HeatmapFigures(data.sweep.id, FigureKind::kErrors, cells, "relative error s of Eq. (41)" + tag, figures);
    const bool stable = std::any_of(cells.optima.begin(), cells.optima.end(),
                                    [](const analysis::CellOptimum& o) { return o.stable_premium_pct.has_value(); });
    if (stable) {
      html += HeatmapFigures(data.sweep.id, FigureKind::kPremium, cells,
                             "premium of the cheapest self-stable gait over the optimum, % of e_hat" + tag, figures);
    }
  }
  return html;
}

std::string FitFileSection(const ReportData& data, const analysis::FitFile& fit, const std::string& path,
                           FigureEmbedder& figures) {
  const nlohmann::ordered_json j = analysis::ToJson(fit);
  std::vector<Row> rows;
  for (const char* key : {"fit", "sweep_id", "solver", "against", "cells", "rms_relative_residual", "max_abs_relative_residual"}) {
    rows.push_back({key, Text(j[key])});
  }
  for (const analysis::FitCoefficient& c : fit.coefficients) {
    rows.push_back({c.name, Text(c.value) + " +- " + Text(c.stderr_value)});
  }
  if (fit.surface) {
    for (const char* key : {"physics_model", "lambda", "lambda_chosen_by", "gcv_score", "effective_dof", "loo_rms_relative"}) {
      rows.push_back({std::string("surface.") + key, Text(j["surface"][key])});
    }
  }
  for (const std::string& d : fit.dropped_terms) rows.push_back({"dropped", d});
  std::string html = HtmlTable({"field", "value"}, rows);
  auto figure = [&](FigureKind kind, const std::string& caption) {
    const plot::FigureRequest request{data.sweep.id, kind, "", "", path, {}};
    return figures.Embed(request, [&]() -> FigureEmbedder::Built {
      plot::CheckFitOfSweep(request, fit);
      if (kind == FigureKind::kSurface) return plot::SurfaceHeatmap(request, fit);
      return plot::ResidualHeatmap(request, fit);
    }, caption);
  };
  if (fit.surface) html += figure(FigureKind::kSurface, "fitted correction surface");
  html += figure(FigureKind::kResiduals, "residuals of the fit");
  return html;
}

}  // namespace hopsweep::client::report
