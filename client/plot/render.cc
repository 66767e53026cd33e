#include "client/plot/render.h"

#include "client/plot/plot_error.h"

namespace hopsweep::plot {
namespace {

template <typename Figure>
void RenderPrefixed(const FigureRequest& request, const Figure& figure, const std::string& path) {
  try {
    Render(figure, path);
  } catch (const PlotError& e) {
    throw PlotError(PlotPrefix(request) + ": " + e.what());
  }
}

}  // namespace

void RenderFigure(const FigureRequest& request, const LinePlot& plot, const std::string& path) {
  RenderPrefixed(request, plot, path);
}

void RenderFigure(const FigureRequest& request, const Heatmap& map, const std::string& path) {
  RenderPrefixed(request, map, path);
}

}  // namespace hopsweep::plot
