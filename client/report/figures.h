#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <variant>

#include "client/analysis/fit_file.h"
#include "client/plot/figure_request.h"
#include "client/plot/figures.h"
#include "client/report/report_data.h"

// The report's figures: built by client/plot from the data loaded once, rendered to PNG in
// memory and embedded in the page. A figure the data cannot make becomes a note
// saying why.

namespace hopsweep::client::report {

class FigureEmbedder {
 public:
  // downloads: where each figure is also written as figures/figNN.svg and its data as
  // figures/figNN.csv, linked under it (empty: not written).
  explicit FigureEmbedder(std::filesystem::path downloads = {}) : downloads_(std::move(downloads)) {}

  using Built = std::variant<plot::LinePlot, plot::Heatmap>;
  // The figure `build` makes for `request` as an embedded PNG, or a note "CAPTION: not drawn:
  // WHY" when building or rendering it throws a UserError.
  std::string Embed(const plot::FigureRequest& request, const std::function<Built()>& build, const std::string& caption);

 private:
  // The figure as SVG and CSV under downloads_, and the links to them.
  std::string Downloads(const plot::FigureRequest& request, const Built& figure, int number);

  std::filesystem::path downloads_;
  int count_ = 0;
};

// e_hat curves (and the motor plot when a cell has V_max), the optimum and the error heatmaps,
// per physics model.
std::string PlotsSection(const ReportData& data, FigureEmbedder& figures);

// A fit file's summary table, then its surface (a surface fit) and residual heatmaps.
std::string FitFileSection(const ReportData& data, const analysis::FitFile& fit, const std::string& path,
                           FigureEmbedder& figures);

}  // namespace hopsweep::client::report
