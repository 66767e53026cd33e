#include "client/report/design_section.h"

namespace hopsweep::client::report {

std::string DesignSection(const DesignReport& r, FigureEmbedder& figures) {
  std::string html = Heading(1, "Design " + r.name) + Note(r.id + ": " + r.summary);
  html += Heading(2, "Best design");
  if (r.best.empty()) return html + Note(r.no_feasible);
  html += HtmlTable({"quantity", "value", "unit"}, r.best);
  const plot::FigureRequest request{r.id, plot::FigureKind::kCurves, "", "", "", {}};
  html += Heading(2, "Pareto fronts");
  html += figures.Embed(request, [&] { return plot::ParetoPlot(r.speed_front); }, plot::kDesignFigures[0].caption);
  html += figures.Embed(request, [&] { return plot::ParetoPlot(r.stability_front); },
                        plot::kDesignFigures[1].caption);
  html += Heading(2, "Convergence");
  html += figures.Embed(request, [&] { return plot::ConvergencePlot(r.convergence); },
                        plot::kDesignFigures[2].caption);
  return html;
}

}  // namespace hopsweep::client::report
