#include "client/report/figures.h"

#include <fstream>
#include <iterator>
#include <set>

#include "client/plot/cell_heatmaps.h"
#include "client/plot/curves.h"
#include "client/plot/fit_heatmaps.h"
#include "client/plot/render.h"
#include "client/report/html.h"
#include "core/model/user_error.h"

namespace hopsweep::client::report {
namespace {

using plot::FigureKind;

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string Text(const nlohmann::ordered_json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

}  // namespace

std::string FigureEmbedder::Embed(const plot::FigureRequest& request, const std::function<Built()>& build,
                                  const std::string& caption) {
  const std::filesystem::path png = scratch_ / (std::string(plot::Name(request.kind)) + std::to_string(count_++) + ".png");
  try {
    std::visit([&](const auto& figure) { plot::RenderFigure(request, figure, png.string()); }, build());
  } catch (const UserError& e) {
    return Note(caption + ": not drawn: " + e.what());
  }
  return Figure(ReadFile(png), caption);
}

std::string PlotsSection(const ReportData& data, FigureEmbedder& figures) {
  std::set<std::string> models;
  bool motor = false;
  for (const auto& o : data.optima) {
    models.insert(analysis::ModelName(o));
    motor = motor || o.motor_limited;
  }
  std::string html = "<h2>Plots</h2>\n";
  for (const std::string& m : models) {
    // A heatmap over cells needs the other columns fixed, so every figure is drawn per model.
    const plot::SweepData cells =
        models.size() > 1 ? plot::SelectCells(data.cells, [&](const analysis::CellOptimum& o) { return analysis::ModelName(o) == m; })
                          : data.cells;
    const std::string tag = models.size() > 1 ? " (model " + m + ")" : "";
    auto figure = [&](FigureKind kind, const std::string& caption) {
      const plot::FigureRequest request{data.sweep.id, kind, "", "", ""};
      return figures.Embed(request, [&]() -> FigureEmbedder::Built {
        if (kind == FigureKind::kCurves || kind == FigureKind::kMotor) return plot::CurvePlot(request, cells);
        return plot::CellHeatmap(request, cells);
      }, caption + tag);
    };
    html += figure(FigureKind::kCurves, "e_hat vs theta0 per cell, optimum marked");
    if (motor) html += figure(FigureKind::kMotor, "motor-limited optimum, infeasible region shaded");
    html += figure(FigureKind::kOptimum, "theta0,opt over two cell axes with Eq. (41) contours");
    html += figure(FigureKind::kErrors, "relative error s of Eq. (41)");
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
    const plot::FigureRequest request{data.sweep.id, kind, "", "", path};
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
