#include "client/plot/figure_csv.h"

#include <cmath>
#include <sstream>

#include "client/output/result_printer.h"

namespace hopsweep::plot {
namespace {

nlohmann::ordered_json Number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }

}  // namespace

std::string FigureCsv(const LinePlot& plot) {
  std::ostringstream out;
  client::RowPrinter rows(client::RowFormat::kCsv, {"series", "x", "y"}, out);
  for (const Series& s : plot.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) rows.Row({s.label, Number(s.x[i]), Number(s.y[i])});
  }
  const auto marks = [&](const std::vector<PointMark>& points, const char* what) {
    for (const PointMark& p : points) {
      const std::string label = p.series < plot.series.size() ? plot.series[p.series].label : "";
      rows.Row({label + ": " + what, Number(p.x), Number(p.y)});
    }
  };
  marks(plot.points, "marked");
  marks(plot.boundaries, "boundary");
  rows.Finish();
  return out.str();
}

std::string FigureCsv(const Heatmap& map) {
  std::ostringstream out;
  client::RowPrinter rows(client::RowFormat::kCsv, {"x", "y", "z"}, out);
  for (std::size_t i = 0; i < map.field.x.size(); ++i) {
    for (std::size_t j = 0; j < map.field.y.size(); ++j) rows.Row({map.field.x[i], map.field.y[j], Number(map.field.at(i, j))});
  }
  rows.Finish();
  return out.str();
}

}  // namespace hopsweep::plot
