// Issue 4 §5: samples per cell of the adaptive optimum search (theta0 = "optimize") against a
// theta0 grid refined by a parabola (what `hopsweep optimum ID` does with a grid sweep), both
// held to the same 0.01 deg accuracy. Cells: the paper's Table 1 rows (SLIP and full model,
// h = 0.7 m) and Fig. 3 (h = 0.57 and 0.70 m). Truth: the science core's own tight search.
//   adaptive_bench   ->  one line per method and setting, then the ratio
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "client/analysis/cell_optima.h"
#include "core/model/optimum.h"
#include "core/model/sample.h"
#include "core/model/sample_fields.h"
#include "core/model/warm_start.h"

namespace {

using namespace hopsweep;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kFromDeg = 5.0, kToDeg = 35.0, kTargetDeg = 0.01;

struct Cell {
  model::HopperParams params;
  double h;
};

std::vector<Cell> Cells() {
  std::vector<Cell> cells;
  const double rows[][2] = {{5, 4000}, {5, 20000}, {20, 10000}, {20, 20000}, {30, 15000}, {30, 20000}};
  for (model::ModelKind kind : {model::ModelKind::kSlip, model::ModelKind::kFull}) {
    for (const auto& r : rows) {
      model::HopperParams p;
      p.model.kind = kind;
      p.robot.mass_kg = r[0];
      p.robot.stiffness_N_per_m = r[1];
      cells.push_back({p, 0.7});
    }
    for (double h : {0.57, 0.70}) {
      model::HopperParams p;
      p.model.kind = kind;
      cells.push_back({p, h});
    }
  }
  return cells;
}

// theta0,opt (deg) from a grid of `step_deg` over [from, to], refined by the parabola.
double GridOptimum(const Cell& c, double step_deg, model::Workspace& ws, int& samples) {
  model::WarmStart warm;
  std::vector<std::pair<double, double>> pts;
  for (double t = kFromDeg; t <= kToDeg + 1e-9; t += step_deg) {
    const model::Sample s = model::ComputeSample(c.params, {c.h, t * kDeg}, ws, warm.Guess(t * kDeg));
    ++samples;
    if (!model::HasGait(s)) continue;
    warm.Remember(t * kDeg, s.apex_speed_m_per_s, s.stats.measured_curvature);
    pts.push_back({t, s.energy_per_metre_J_per_m});
  }
  const auto best = std::min_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.second < b.second; });
  const std::size_t i = static_cast<std::size_t>(best - pts.begin());
  if (i == 0 || i + 1 == pts.size()) return best->first;
  const auto v = analysis::ParabolaMinimum(pts[i - 1].first, pts[i - 1].second, pts[i].first,
                                           pts[i].second, pts[i + 1].first, pts[i + 1].second);
  return v ? v->first : best->first;
}

}  // namespace

int main() {
  const std::vector<Cell> cells = Cells();
  model::Workspace ws;
  std::vector<double> truth;
  for (const Cell& c : cells) truth.push_back(model::FindOptimum(c.params, c.h, ws).theta0_opt_rad / kDeg);

  std::printf("%zu cells (Table 1 rows and Fig. 3, SLIP and full), theta0 in [%g, %g] deg, target %g deg\n",
              cells.size(), kFromDeg, kToDeg, kTargetDeg);
  double grid_best = 0;  // samples per cell of the coarsest grid meeting the target
  for (double step : {2.0, 1.0, 0.9, 0.8, 0.75, 0.7, 0.6, 0.5, 0.25, 0.1}) {
    int samples = 0;
    double worst = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      worst = std::max(worst, std::abs(GridOptimum(cells[i], step, ws, samples) - truth[i]));
    }
    const double per_cell = static_cast<double>(samples) / static_cast<double>(cells.size());
    std::printf("grid step %5.2f deg + parabola: %6.1f samples/cell, max error %.4f deg%s\n", step,
                per_cell, worst, worst <= kTargetDeg ? "  (meets target)" : "");
    if (worst <= kTargetDeg && grid_best == 0) grid_best = per_cell;
  }
  double adaptive_best = 0;
  for (double scan : {10.0, 7.5, 5.0, 3.0, 2.0}) {
    int samples = 0;
    double worst = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const model::OptimumResult r = model::FindOptimum(
          cells[i].params, cells[i].h, ws,
          model::AdaptiveOptimumOptions(kFromDeg * kDeg, kToDeg * kDeg, kTargetDeg * kDeg, scan * kDeg));
      samples += r.samples;
      worst = std::max(worst, std::abs(r.theta0_opt_rad / kDeg - truth[i]));
    }
    const double per_cell = static_cast<double>(samples) / static_cast<double>(cells.size());
    std::printf("adaptive, scan %4.1f deg + Brent: %6.1f samples/cell, max error %.4f deg%s\n", scan,
                per_cell, worst, worst <= kTargetDeg ? "  (meets target)" : "");
    if (worst <= kTargetDeg && (adaptive_best == 0 || per_cell < adaptive_best)) adaptive_best = per_cell;
  }
  if (grid_best > 0 && adaptive_best > 0) {
    std::printf("samples per cell at %g deg: grid %.1f / adaptive %.1f = %.1fx fewer\n", kTargetDeg,
                grid_best, adaptive_best, grid_best / adaptive_best);
  }
  return 0;
}
