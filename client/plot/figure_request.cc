#include "client/plot/figure_request.h"

#include "core/protocol/enum_names.h"

namespace hopsweep::plot {
namespace {

constexpr protocol::EnumNames<FigureKind, 7> kNames = {{
    {FigureKind::kCurves, "curves"},
    {FigureKind::kOptimum, "optimum"},
    {FigureKind::kErrors, "errors"},
    {FigureKind::kMotor, "motor"},
    {FigureKind::kSurface, "surface"},
    {FigureKind::kResiduals, "residuals"},
    {FigureKind::kPremium, "premium"},
}};

}  // namespace

std::string_view Name(FigureKind kind) { return protocol::NameIn(kNames, kind); }
std::optional<FigureKind> ParseFigureKind(std::string_view name) { return protocol::ParseIn(kNames, name); }
std::string FigureKindNames() { return protocol::NamesIn(kNames); }

std::string PlotPrefix(const FigureRequest& request) { return "plot " + std::string(Name(request.kind)); }

}  // namespace hopsweep::plot
