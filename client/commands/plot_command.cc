#include <cmath>
#include <ostream>

#include "client/commands/analysis_commands.h"
#include "client/commands/stored_sweep.h"
#include "client/design/design_figure_data.h"
#include "client/plot/cell_heatmaps.h"
#include "client/plot/curves.h"
#include "client/plot/figures.h"
#include "client/plot/fit_heatmaps.h"
#include "client/plot/plot_stream.h"
#include "client/plot/render.h"
#include "client/plot/sweep_data.h"
#include "core/model/validation_error.h"
#include "core/store/results_store.h"

// hopsweep plot: reads a stored sweep (or a fit file), prepares plain data for client/plot and
// renders one figure. All input is checked before anything is drawn.

namespace hopsweep::client {
namespace {

plot::FigureRequest Request(const PlotCommand& c) {
  const std::optional<plot::FigureKind> kind = plot::ParseFigureKind(c.kind);
  if (!kind) throw model::ValidationError("kind", c.kind, "one of " + plot::FigureKindNames());
  return {c.sweep_id, *kind, c.x_axis, c.y_axis, c.fit_path, {}};
}

}  // namespace

Registered AddPlot(CLI::App& sub) {
  auto c = std::make_shared<PlotCommand>();
  sub.add_option("id", c->sweep_id, "sweep id, or a design's id (pareto, pareto_stability, convergence)")->required();
  sub.add_option("kind", c->kind,
                 "curves | optimum | errors | motor | surface | residuals | premium; a design: pareto | pareto_stability | convergence")
      ->required();
  sub.add_option("--db", c->db, "results database")->required();
  sub.add_option("--out", c->out, "output file, .png or .svg")->required();
  sub.add_option("--fit", c->fit_path, "fit file from hopsweep fit --out (surface, residuals)");
  sub.add_option("--x", c->x_axis, "heatmap x axis (cell column, e.g. m)");
  sub.add_option("--y", c->y_axis, "heatmap y axis (cell column, e.g. k)");
  sub.add_option("--where", c->where, "select cells, e.g. \"model = 'full'\"");
  return Bind(c, RunPlot);
}

// A design's figures (pareto, pareto_stability, convergence: docs/design.md), from its stored run.
int RunDesignPlot(const PlotCommand& c, std::ostream& out) {
  if (!plot::DeviceForPath(c.out)) throw model::ValidationError("--out", c.out, "a file name ending in .png or .svg");
  RequireDatabase(c.db, "plot");
  store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
  const design::StoredDesign d = LoadDesign(store, c.sweep_id);
  plot::Render(design::DesignFigure(d, c.kind), c.out);
  const std::vector<design::Evaluation>& all = d.run.evaluations;
  out << "wrote " << c.out << " (" << c.kind << ", " << all.size() << " evaluations)\n";
  return 0;
}

int RunPlot(const PlotCommand& c, std::ostream& out) {
  if (plot::IsDesignFigure(c.kind)) return RunDesignPlot(c, out);
  const plot::FigureRequest request = Request(c);
  if (!plot::DeviceForPath(c.out)) throw model::ValidationError("--out", c.out, "a file name ending in .png or .svg");
  std::size_t cells = 0;
  if (request.kind == plot::FigureKind::kSurface || request.kind == plot::FigureKind::kResiduals) {
    const analysis::FitFile fit = plot::ReadPlotFit(request);
    const plot::Heatmap map = request.kind == plot::FigureKind::kSurface ? plot::SurfaceHeatmap(request, fit)
                                                                         : plot::ResidualHeatmap(request, fit);
    cells = map.field.z.size();
    plot::RenderFigure(request, map, c.out);
  } else {
    RequireDatabase(c.db, "plot");
    store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
    RequireSweep(store, c.db, c.sweep_id);
    const plot::SweepData data = plot::LoadSweepData(store, c.sweep_id, c.where);
    cells = data.optima.size();
    if (request.kind == plot::FigureKind::kCurves || request.kind == plot::FigureKind::kMotor) {
      plot::RenderFigure(request, plot::CurvePlot(request, data), c.out);
    } else {
      plot::RenderFigure(request, plot::CellHeatmap(request, data), c.out);
    }
  }
  out << "wrote " << c.out << " (" << c.kind << ", " << cells << (c.kind == "surface" ? " nodes" : " cells") << ")\n";
  return 0;
}

}  // namespace hopsweep::client
