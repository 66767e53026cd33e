#include "client/plot/figure_request.h"

#include <array>
#include <utility>

namespace hopsweep::plot {
namespace {

constexpr std::array<std::pair<FigureKind, std::string_view>, 7> kNames = {{
    {FigureKind::kCurves, "curves"},
    {FigureKind::kOptimum, "optimum"},
    {FigureKind::kErrors, "errors"},
    {FigureKind::kMotor, "motor"},
    {FigureKind::kSurface, "surface"},
    {FigureKind::kResiduals, "residuals"},
    {FigureKind::kPremium, "premium"},
}};

}  // namespace

std::string_view Name(FigureKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "?";
}

std::optional<FigureKind> ParseFigureKind(std::string_view name) {
  for (const auto& [k, n] : kNames) {
    if (n == name) return k;
  }
  return std::nullopt;
}

std::string FigureKindNames() {
  std::string names;
  for (const auto& [k, name] : kNames) names += (names.empty() ? "" : "|") + std::string(name);
  return names;
}

std::string PlotPrefix(const FigureRequest& request) { return "plot " + std::string(Name(request.kind)); }

}  // namespace hopsweep::plot
