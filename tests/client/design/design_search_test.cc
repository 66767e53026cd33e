#include "client/design/design_search.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "client/design/design_json.h"
#include "client/design/local_evaluator.h"
#include "core/design/design_spec.h"

// The search against a dense grid of the same design space, evaluated by the same per-cell
// optimum search (a design spec whose scan is the grid and whose budget stops it there).

namespace hopsweep::design {
namespace {

std::string Example(const std::string& name) { return std::string(HOPSWEEP_SOURCE_DIR) + "/examples/" + name; }

DesignRun Search(const DesignSpec& spec) {
  return SearchDesign(spec, [&](const std::vector<std::vector<double>>& x) { return EvaluateHere(spec, x, 2); });
}

// The same design space as a grid of `points` per variable, nothing else evaluated.
DesignRun Grid(DesignSpec spec, int points) {
  spec.search.scan = points;
  spec.search.max_evaluations = static_cast<int>(std::pow(points, spec.variables.size()));
  return Search(spec);
}

// One grid step of variable i, in the search's (log) unit: how close two answers must agree.
double GridStep(const DesignVariable& v, int points) {
  return (v.log ? std::log(v.to / v.from) : v.to - v.from) / (points - 1);
}
double Distance(const DesignVariable& v, double a, double b) {
  return v.log ? std::abs(std::log(a / b)) : std::abs(a - b);
}

void ExpectSameOptimum(const DesignSpec& spec, const DesignRun& run, const DesignRun& grid, int points) {
  ASSERT_TRUE(run.best.has_value());
  ASSERT_TRUE(grid.best.has_value());
  const Evaluation& b = run.evaluations[*run.best];
  const Evaluation& g = grid.evaluations[*grid.best];
  // Never worse than the grid's best by more than the evaluation's own noise: e_hat is resolved
  // to a few parts in 1e6 by the theta0 search at tol 0.01 deg (flat minimum, c ~ 10 rad^-2).
  EXPECT_LE(b.objective_J_per_m, g.objective_J_per_m * (1 + 1e-5));
  for (std::size_t i = 0; i < spec.variables.size(); ++i) {
    EXPECT_LE(Distance(spec.variables[i], b.x[i], g.x[i]), GridStep(spec.variables[i], points))
        << spec.variables[i].name << ": search " << b.x[i] << ", grid " << g.x[i];
  }
  EXPECT_GE(grid.evaluations.size(), 10 * run.optimum_evaluations);
}

TEST(DesignSearch, OneVariableMatchesADenseGrid) {
  const DesignSpec spec = LoadDesignFile(Example("redesign-fig3.toml"));
  const DesignRun run = Search(spec);
  constexpr int kGrid = 301;
  ExpectSameOptimum(spec, run, Grid(spec, kGrid), kGrid);
  const Evaluation& b = run.evaluations[*run.best];
  // Past k_m g_e = sqrt(b r) the motor follows ever slower legs: the optimum is where theta0,crit
  // costs more than b_tot saves, so the voltage limit binds there.
  EXPECT_GT(b.x[0] * 0.04, std::sqrt(5.0 * 4.0));
  EXPECT_EQ(b.active_constraints, std::vector<std::string>{"motor_feasible"});
  EXPECT_LE(static_cast<int>(run.evaluations.size()), spec.search.max_evaluations);
}

TEST(DesignSearch, FrontSearchesAddNonDominatedDesigns) {
  DesignSpec spec = LoadDesignFile(Example("redesign-fig3.toml"));
  spec.search.front_points = 0;
  spec.search.max_evaluations = 200;
  const DesignRun plain = Search(spec);
  spec.search.front_points = 4;
  const DesignRun fronts = Search(spec);
  // The optimum's search is the same either way and comes first; a front's search may only find
  // a cheaper design still.
  EXPECT_EQ(fronts.optimum_evaluations, plain.optimum_evaluations);
  EXPECT_LE(fronts.evaluations[*fronts.best].objective_J_per_m, plain.evaluations[*plain.best].objective_J_per_m);
  EXPECT_GT(fronts.evaluations.size(), plain.evaluations.size());
  EXPECT_GT(fronts.pareto_speed.size(), plain.pareto_speed.size());
  // Every front member is feasible and no evaluation dominates it.
  for (std::size_t i : fronts.pareto_speed) {
    const Evaluation& f = fronts.evaluations[i];
    ASSERT_TRUE(f.feasible);
    for (const Evaluation& e : fronts.evaluations) {
      if (!e.feasible) continue;
      EXPECT_FALSE(e.objective_J_per_m <= f.objective_J_per_m && e.speed_m_per_s >= f.speed_m_per_s &&
                   (e.objective_J_per_m < f.objective_J_per_m || e.speed_m_per_s > f.speed_m_per_s));
    }
  }
}

TEST(DesignSearch, TheStableDesignSitsOnTheStableSetsEdge) {
  const DesignSpec spec = LoadDesignFile(Example("redesign-fig3-stable.toml"));
  const DesignRun run = Search(spec);
  constexpr int kGrid = 301;
  ExpectSameOptimum(spec, run, Grid(spec, kGrid), kGrid);
  const Evaluation& b = run.evaluations[*run.best];
  const DesignRun plain = Search(LoadDesignFile(Example("redesign-fig3.toml")));
  // Stability needs theta0 >= theta0_stable_from, which the motor follows only up to a smaller
  // g_e than the energy optimum alone: a smaller g_e, a dearer gait.
  EXPECT_LT(b.x[0], plain.evaluations[*plain.best].x[0]);
  EXPECT_GT(b.objective_J_per_m, plain.evaluations[*plain.best].objective_J_per_m);
  EXPECT_LT(std::abs(b.apex_eigenvalue), 1.0);
}

TEST(DesignSearch, TwoVariablesMatchADenseGrid) {
  DesignSpec spec = LoadDesignFile(Example("redesign-fig3.toml"));
  DesignVariable k;
  k.name = "k";
  k.field = model::FindParamField("k");
  k.from = 5000.0;
  k.to = 20000.0;
  spec.variables.push_back(k);
  spec.search.scan = 5;
  spec.search.max_evaluations = 120;
  const DesignRun run = Search(spec);
  constexpr int kGrid = 41;
  ExpectSameOptimum(spec, run, Grid(spec, kGrid), kGrid);
}

TEST(DesignSearch, NoFeasibleDesignIsSaidPlainly) {
  DesignSpec spec = LoadDesignFile(Example("redesign-fig3.toml"));
  spec.constraints.min_speed_m_per_s = 40.0;  // no gait of this robot runs at 40 m/s
  const DesignRun run = Search(spec);
  EXPECT_FALSE(run.best.has_value());
  EXPECT_EQ(run.evaluations.size(), run.scan_evaluations);
  EXPECT_EQ(run.optimum_evaluations, run.scan_evaluations);
  const nlohmann::json j = DesignRunToJson(spec, run);
  EXPECT_TRUE(j["best"].is_null());
  EXPECT_NE(j["message"].get<std::string>().find("no evaluated design is feasible (9 evaluated"), std::string::npos)
      << j["message"];
  EXPECT_NE(DesignRunToText(spec, run).find("no evaluated design is feasible"), std::string::npos);
  EXPECT_EQ(DesignRunToText(spec, run).find("best design"), std::string::npos);
}

TEST(DesignSearch, JsonNamesEveryVariableAndTheFronts) {
  const DesignSpec spec = LoadDesignFile(Example("redesign-fig3.toml"));
  const DesignRun run = Search(spec);
  const nlohmann::json j = DesignRunToJson(spec, run);
  EXPECT_EQ(j["best"]["params"]["ge"].get<double>(), run.evaluations[*run.best].x[0]);
  for (const char* key : {"theta0_deg", "ehat", "apex_eigenvalue", "active_constraints", "voltage_margin_V"}) {
    EXPECT_TRUE(j["best"].contains(key)) << key;
  }
  EXPECT_EQ(j["evaluations"].get<std::size_t>(), run.evaluations.size());
  EXPECT_EQ(j["convergence"].size(), run.evaluations.size());
  ASSERT_FALSE(j["pareto"]["speed"].empty());
  // A front runs from the least e_hat up, each member faster than the one before.
  double last_ehat = -1, last_speed = -1;
  for (const auto& p : j["pareto"]["speed"]) {
    EXPECT_GT(p["ehat"].get<double>(), last_ehat);
    EXPECT_GT(p["speed_m_per_s"].get<double>(), last_speed);
    last_ehat = p["ehat"].get<double>();
    last_speed = p["speed_m_per_s"].get<double>();
  }
  EXPECT_EQ(j["pareto"]["speed"][0]["ehat"].get<double>(), j["best"]["ehat"].get<double>());
}

TEST(DesignSearch, SeveralApexHeightsAreAveraged) {
  std::ifstream in(Example("redesign-fig3.toml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string spec_text = text.str();
  const std::string h = "h = 0.57        # m";
  ASSERT_NE(spec_text.find(h), std::string::npos);
  spec_text.replace(spec_text.find(h), h.size(), "h = [0.57, 0.70]");
  const DesignSpec spec = ParseDesignSpec(spec_text, "heights.toml");
  ASSERT_EQ(spec.base.total_points, 2u);
  const Evaluation e = EvaluateHere(spec, {{300.0}}, 2)[0];
  ASSERT_TRUE(e.feasible) << e.verdict;
  ASSERT_EQ(e.cells.size(), 2u);
  // The mean of the two heights' optima, as written (one rounding of the sum and one of /2).
  EXPECT_EQ(e.objective_J_per_m, (e.cells[0].ehat_J_per_m + e.cells[1].ehat_J_per_m) / 2);
  EXPECT_LT(e.cells[0].ehat_J_per_m, e.cells[1].ehat_J_per_m);  // a higher hop costs more per metre
}

TEST(DesignSearch, ARepeatedRunAsksForTheSameDesigns) {
  const DesignSpec spec = LoadDesignFile(Example("redesign-fig3.toml"));
  const DesignRun a = Search(spec);
  const DesignRun b = Search(spec);
  ASSERT_EQ(a.evaluations.size(), b.evaluations.size());
  for (std::size_t i = 0; i < a.evaluations.size(); ++i) EXPECT_EQ(a.evaluations[i].x, b.evaluations[i].x);
}

}  // namespace
}  // namespace hopsweep::design
