#include "client/analysis/error_table.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "client/analysis/fits.h"
#include "core/model/analytic.h"
#include "core/model/units.h"

namespace hopsweep::analysis {
namespace {

std::vector<ErrorFormula> Formulas(const std::vector<CellOptimum>& optima) {
  std::vector<ErrorFormula> formulas = {{"prefactor_free", 1.0},
                                        {"eq40", model::kPrefactorEq40},
                                        {"eq41", model::kPrefactorEq41},
                                        {"consistent", model::ConsistentPrefactor()}};
  const std::vector<FitPoint> points = FitPointsOf(optima);
  if (points.size() >= 2) {
    auto solver = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR);
    formulas.push_back({"fitted", FitGlobalFactor(points, *solver).values[0]});
  }
  return formulas;
}

ErrorStatistics Statistics(const std::vector<const CellErrors*>& cells, std::size_t formula) {
  double sum = 0, sq = 0, max_abs = 0;
  for (const CellErrors* c : cells) {
    const double s = c->formulas[formula].s_percent;
    sum += s;
    sq += s * s;
    max_abs = std::max(max_abs, std::abs(s));
  }
  const double n = static_cast<double>(cells.size());
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sq / n - mean * mean)), max_abs};
}

}  // namespace

ErrorTable ComputeErrors(const std::vector<CellOptimum>& optima, const std::string& by) {
  ErrorTable table;
  table.formulas = Formulas(optima);
  const model::ParamField* by_field = by.empty() ? nullptr : FindCellField(by);
  std::map<std::string, std::vector<const CellErrors*>> groups;
  table.cells.reserve(optima.size());  // the groups point into it
  for (const CellOptimum& o : optima) {
    CellErrors& cell = table.cells.emplace_back();
    const std::optional<double> an = PrefactorFree(o);
    if (!an) continue;
    for (const ErrorFormula& f : table.formulas) {
      const double theta = f.factor * *an / model::kDegToRad;
      cell.formulas.push_back({theta, 100.0 * (o.theta0_opt_deg - theta) / o.theta0_opt_deg});
    }
    groups[by_field ? by + "=" + CellText(o, *by_field) : "all"].push_back(&cell);
  }
  for (const auto& [name, cells] : groups) {
    ErrorGroup& group = table.groups.emplace_back();
    group.name = name;
    group.cells = cells.size();
    for (std::size_t f = 0; f < table.formulas.size(); ++f) group.formulas.push_back(Statistics(cells, f));
  }
  return table;
}

}  // namespace hopsweep::analysis
