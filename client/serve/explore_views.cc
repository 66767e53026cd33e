#include "client/serve/explore_views.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "client/analysis/cell_columns.h"
#include "client/analysis/error_table.h"
#include "client/serve/curve_thinning.h"

namespace hopsweep::serve {
namespace {

// The page shows 5 significant digits: 7 keep its readouts exact and /cells half as long as
// full doubles (10^4 cells: ~1.4 MB -> ~0.9 MB).
double Shown(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", v);
  return std::strtod(text, nullptr);
}

nlohmann::json Optional(const std::optional<double>& v) { return v ? nlohmann::json(Shown(*v)) : nlohmann::json(nullptr); }

// s of Eq. (41) per cell, in the optima's order; null where it does not apply (or cannot be had).
std::vector<nlohmann::json> Eq41Errors(const std::vector<analysis::CellOptimum>& optima) {
  std::vector<nlohmann::json> s(optima.size(), nullptr);
  try {
    const analysis::ErrorTable table = analysis::ComputeErrors(optima, "");
    for (std::size_t f = 0; f < table.formulas.size(); ++f) {
      if (table.formulas[f].name != "eq41") continue;
      for (std::size_t i = 0; i < optima.size(); ++i) {
        if (!table.cells[i].formulas.empty()) s[i] = Shown(table.cells[i].formulas[f].s_percent);
      }
    }
  } catch (const std::exception&) {
    // The fitted factor needs two cells; the views' notes say so already (AddErrors).
  }
  return s;
}

}  // namespace

nlohmann::json CellJson(const analysis::CellOptimum& o, const std::string& column) {
  if (const std::optional<double> v = analysis::ShownNumber(o, column)) return *v;
  const std::string text = analysis::CellText(o, column);
  return text.empty() ? nlohmann::json(nullptr) : nlohmann::json(text);
}

CellsView BuildCellsView(const std::vector<analysis::CellOptimum>& optima) {
  CellsView v;
  v.varying = plot::VaryingColumns(optima);
  v.table.columns = {"cell_id"};
  v.table.columns.insert(v.table.columns.end(), v.varying.begin(), v.varying.end());
  for (const char* c : {"theta0_opt_deg", "ehat_min", "s_eq41", "stable_premium_pct", "theta0_stable_from_deg"}) {
    v.table.columns.emplace_back(c);
  }
  const std::vector<nlohmann::json> s = Eq41Errors(optima);
  for (std::size_t i = 0; i < optima.size(); ++i) {
    const analysis::CellOptimum& o = optima[i];
    nlohmann::json row = nlohmann::json::array({o.cell_id});
    for (const std::string& c : v.varying) row.push_back(CellJson(o, c));
    row.push_back(Shown(o.theta0_opt_deg));
    row.push_back(Shown(o.ehat_min));
    row.push_back(s[i]);
    row.push_back(Optional(o.stable_premium_pct));
    row.push_back(o.stable_boundary ? Optional(o.theta0_stable_from_deg) : nlohmann::json(nullptr));
    v.table.rows.push_back(std::move(row));
  }
  return v;
}

nlohmann::ordered_json CurveJson(std::int64_t cell_id, const std::vector<plot::SamplePoint>& samples,
                                 std::size_t max_points) {
  std::vector<const plot::SamplePoint*> gait;
  std::vector<double> ehat;
  for (const plot::SamplePoint& p : samples) {
    if (!p.gait || !std::isfinite(p.ehat)) continue;
    gait.push_back(&p);
    ehat.push_back(p.ehat);
  }
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t i : ThinCurve(ehat, max_points)) {
    const plot::SamplePoint& p = *gait[i];
    points.push_back({p.theta_deg, p.ehat, std::isfinite(p.eigenvalue) ? nlohmann::json(p.eigenvalue) : nlohmann::json(nullptr),
                      p.motor_feasible});
  }
  return {{"cell_id", cell_id}, {"stored", gait.size()}, {"points", points}};
}

}  // namespace hopsweep::serve
