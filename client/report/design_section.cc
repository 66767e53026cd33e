#include "client/report/design_section.h"

namespace hopsweep::client::report {

std::string DesignSection(const DesignReport& r, FigureEmbedder& figures) {
  std::string html = "<h1>Design " + Escape(r.name) + "</h1>\n" + Note(r.id + ": " + r.summary);
  html += "<h2>Best design</h2>\n";
  if (r.best.empty()) return html + Note(r.no_feasible);
  html += HtmlTable({"quantity", "value", "unit"}, r.best);
  const plot::FigureRequest request{r.id, plot::FigureKind::kCurves, "", "", "", {}};
  html += "<h2>Pareto fronts</h2>\n";
  html += figures.Embed(request, [&] { return plot::ParetoPlot(r.speed_front); }, "e_hat against forward speed");
  html += figures.Embed(request, [&] { return plot::ParetoPlot(r.stability_front); },
                        "e_hat against the stability margin 1 - |lambda|");
  html += "<h2>Convergence</h2>\n";
  html += figures.Embed(request, [&] { return plot::ConvergencePlot(r.convergence); },
                        "the least feasible e_hat after each evaluation");
  return html;
}

}  // namespace hopsweep::client::report
