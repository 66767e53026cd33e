#include "client/plot/render.h"

#include "client/plot/plot_error.h"

namespace hopsweep::plot {
namespace {

template <typename Draw>
auto Prefixed(const FigureRequest& request, const Draw& draw) {
  try {
    return draw();
  } catch (const PlotError& e) {
    throw PlotError(PlotPrefix(request) + ": " + e.what());
  }
}

}  // namespace

void RenderFigure(const FigureRequest& request, const LinePlot& plot, const std::string& path) {
  Prefixed(request, [&] { Render(plot, path); });
}

void RenderFigure(const FigureRequest& request, const Heatmap& map, const std::string& path) {
  Prefixed(request, [&] { Render(map, path); });
}

std::string RenderFigureBytes(const FigureRequest& request, const LinePlot& plot, Device device) {
  return Prefixed(request, [&] { return RenderBytes(plot, device); });
}

std::string RenderFigureBytes(const FigureRequest& request, const Heatmap& map, Device device) {
  return Prefixed(request, [&] { return RenderBytes(map, device); });
}

}  // namespace hopsweep::plot
