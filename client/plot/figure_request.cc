#include "client/plot/figure_request.h"

#include "core/model/enum_names.h"

namespace hopsweep::plot {
namespace {

constexpr model::EnumNames<FigureKind, 7> kNames = {{
    {FigureKind::kCurves, "curves"},
    {FigureKind::kOptimum, "optimum"},
    {FigureKind::kErrors, "errors"},
    {FigureKind::kMotor, "motor"},
    {FigureKind::kSurface, "surface"},
    {FigureKind::kResiduals, "residuals"},
    {FigureKind::kPremium, "premium"},
}};

}  // namespace

std::string_view Name(FigureKind kind) { return model::NameIn(kNames, kind); }
std::optional<FigureKind> ParseFigureKind(std::string_view name) { return model::ParseIn(kNames, name); }
std::string FigureKindNames() { return model::NamesIn(kNames); }

std::string PlotPrefix(const FigureRequest& request) { return "plot " + std::string(Name(request.kind)); }

}  // namespace hopsweep::plot
