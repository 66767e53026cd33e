#include "client/design/design_search.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <optional>
#include <nlopt.hpp>

namespace hopsweep::design {
namespace {

double Speed(const Evaluation& e) { return e.speed_m_per_s; }
double Margin(const Evaluation& e) { return e.stability_margin; }

// The designs evaluated so far, each once, and the convergence curve.
class Ledger {
 public:
  Ledger(const DesignSpec& spec, const BatchEvaluator& evaluate, DesignRun& run)
      : spec_(spec), evaluate_(evaluate), run_(run) {}

  // The evaluations of `designs`, computing only those not seen before, as one batch.
  std::vector<const Evaluation*> Get(const std::vector<std::vector<double>>& designs) {
    std::vector<std::vector<double>> fresh;
    for (const auto& x : designs) {
      if (!index_.count(x) && std::find(fresh.begin(), fresh.end(), x) == fresh.end()) fresh.push_back(x);
    }
    if (!fresh.empty()) {
      for (Evaluation& e : evaluate_(fresh)) Add(std::move(e));
    }
    std::vector<const Evaluation*> out;
    for (const auto& x : designs) out.push_back(&run_.evaluations[index_.at(x)]);
    return out;
  }
  std::size_t size() const { return run_.evaluations.size(); }

 private:
  void Add(Evaluation e) {
    const std::size_t i = run_.evaluations.size();
    index_[e.x] = i;
    if (e.feasible && (!run_.best || e.objective_J_per_m < run_.evaluations[*run_.best].objective_J_per_m)) {
      run_.best = i;
    }
    run_.evaluations.push_back(std::move(e));
    run_.best_so_far.push_back(run_.best ? run_.evaluations[*run_.best].objective_J_per_m
                                         : std::numeric_limits<double>::quiet_NaN());
  }

  const DesignSpec& spec_;
  const BatchEvaluator& evaluate_;
  DesignRun& run_;
  std::map<std::vector<double>, std::size_t> index_;
};

std::vector<double> ToUnit(const DesignSpec& spec, const std::vector<double>& x) {
  std::vector<double> u;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const DesignVariable& v = spec.variables[i];
    u.push_back(v.log ? std::log(x[i] / v.from) / std::log(v.to / v.from) : (x[i] - v.from) / (v.to - v.from));
  }
  return u;
}

// scan^n designs, the first variable slowest.
std::vector<std::vector<double>> ScanDesigns(const DesignSpec& spec) {
  const std::size_t n = spec.variables.size();
  const int s = spec.search.scan;
  std::size_t total = 1;
  for (std::size_t i = 0; i < n; ++i) total *= static_cast<std::size_t>(s);
  std::vector<std::vector<double>> designs;
  for (std::size_t k = 0; k < total; ++k) {
    std::vector<double> u(n);
    std::size_t rest = k;
    for (std::size_t i = n; i-- > 0;) {
      u[i] = static_cast<double>(rest % s) / (s - 1);
      rest /= s;
    }
    designs.push_back(FromUnit(spec, u));
  }
  return designs;
}

// e as `judge` sees it (the same constraints as the run's: e itself).
Evaluation Rejudged(const DesignSpec& judge, const DesignSpec& spec, const Evaluation& e) {
  return &judge == &spec ? e : Judge(judge, e.x, e.cells);
}

// The best feasible evaluation under `judge`'s constraints, if any.
std::optional<std::size_t> BestUnder(const DesignSpec& judge, const DesignSpec& spec, const DesignRun& run) {
  std::optional<std::size_t> best;
  double value = INFINITY;
  for (std::size_t i = 0; i < run.evaluations.size(); ++i) {
    const Evaluation e = Rejudged(judge, spec, run.evaluations[i]);
    if (e.feasible && e.objective_J_per_m < value) {
      best = i;
      value = e.objective_J_per_m;
    }
  }
  return best;
}

// Subplex from evaluation `start`, inside the scan cells around it, judged by `judge` (the spec,
// or the spec with a tighter constraint for a point of a Pareto front). Returns why it stopped.
std::string LocalSearch(const DesignSpec& judge, const DesignSpec& spec, Ledger& ledger, const DesignRun& run,
                        std::size_t start) {
  const std::size_t n = spec.variables.size();
  const double cell = 1.0 / (spec.search.scan - 1);
  std::vector<double> u = ToUnit(spec, run.evaluations[start].x);
  std::vector<double> lower(n), upper(n);
  for (std::size_t i = 0; i < n; ++i) {
    u[i] = std::clamp(u[i], 0.0, 1.0);
    lower[i] = std::max(0.0, u[i] - cell);
    upper[i] = std::min(1.0, u[i] + cell);
  }
  if (static_cast<int>(ledger.size()) >= spec.search.max_evaluations) return "max_evaluations reached";
  nlopt::opt opt(nlopt::LN_SBPLX, static_cast<unsigned>(n));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_xtol_abs(spec.search.xtol);
  opt.set_initial_step(cell / 2);
  // An evaluator's exception (a refused submit, a lost fleet) would reach nlopt, which keeps only
  // "nlopt failure": it is kept here, the search stopped, and thrown again as it was.
  struct Context { const DesignSpec* judge; const DesignSpec* spec; Ledger* ledger; std::exception_ptr error; };
  Context context{&judge, &spec, &ledger, nullptr};
  opt.set_min_objective(
      [](unsigned, const double* x, double*, void* data) -> double {
        auto* c = static_cast<Context*>(data);
        const std::vector<double> unit(x, x + c->spec->variables.size());
        if (static_cast<int>(c->ledger->size()) >= c->spec->search.max_evaluations) throw nlopt::forced_stop();
        try {
          const Evaluation e = Rejudged(*c->judge, *c->spec, *c->ledger->Get({FromUnit(*c->spec, unit)})[0]);
          return e.feasible ? e.objective_J_per_m : HUGE_VAL;
        } catch (...) {
          c->error = std::current_exception();
          throw nlopt::forced_stop();
        }
      },
      &context);
  double value = 0;
  try {
    const nlopt::result r = opt.optimize(u, value);
    return r == nlopt::XTOL_REACHED ? "converged: x tolerance reached" : "nlopt result " + std::to_string(r);
  } catch (const nlopt::forced_stop&) {
    if (context.error) std::rethrow_exception(context.error);
    return "max_evaluations reached";
  } catch (const nlopt::roundoff_limited&) {
    return "converged: limited by round-off";
  }
}

// An epsilon-constraint front: the least e_hat subject to score >= each of `levels` evenly
// between the best design's score and the best score seen, each a local search from the best
// design meeting it. Its evaluations join the run's; the front is then read off them all.
void FrontSearches(const DesignSpec& spec, Ledger& ledger, DesignRun& run, double (*score)(const Evaluation&),
                   void (*require)(DesignSpec&, double)) {
  const int levels = spec.search.front_points;
  const double from = score(run.evaluations[*run.best]);
  double to = from;
  for (const Evaluation& e : run.evaluations) {
    if (e.feasible && std::isfinite(score(e))) to = std::max(to, score(e));
  }
  if (!(std::isfinite(from) && to > from)) return;
  for (int k = 1; k <= levels; ++k) {
    DesignSpec judge = spec;
    require(judge, from + (to - from) * k / (levels + 1));
    const std::optional<std::size_t> start = BestUnder(judge, spec, run);
    if (start) LocalSearch(judge, spec, ledger, run, *start);
  }
}

void RequireSpeed(DesignSpec& s, double v) { s.constraints.min_speed_m_per_s = std::max(s.constraints.min_speed_m_per_s, v); }
void RequireMargin(DesignSpec& s, double m) { s.constraints.min_stability_margin = std::max(s.constraints.min_stability_margin, m); }

}  // namespace

std::vector<double> FromUnit(const DesignSpec& spec, const std::vector<double>& u) {
  std::vector<double> x;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const DesignVariable& v = spec.variables[i];
    const double t = std::clamp(u[i], 0.0, 1.0);
    // The ends exactly, not through exp/log: a bound is a design as written.
    if (t == 0.0) x.push_back(v.from);
    else if (t == 1.0) x.push_back(v.to);
    else x.push_back(v.log ? v.from * std::pow(v.to / v.from, t) : v.from + t * (v.to - v.from));
  }
  return x;
}

std::vector<std::size_t> ParetoFront(const std::vector<Evaluation>& evaluations, double (*score)(const Evaluation&)) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    if (evaluations[i].feasible) order.push_back(i);
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Evaluation& x = evaluations[a];
    const Evaluation& y = evaluations[b];
    if (x.objective_J_per_m != y.objective_J_per_m) return x.objective_J_per_m < y.objective_J_per_m;
    return score(x) > score(y);
  });
  std::vector<std::size_t> front;
  double best_score = -INFINITY;
  for (std::size_t i : order) {
    if (score(evaluations[i]) > best_score) {
      front.push_back(i);
      best_score = score(evaluations[i]);
    }
  }
  return front;
}

DesignRun SearchDesign(const DesignSpec& spec, const BatchEvaluator& evaluate) {
  DesignRun run;
  Ledger ledger(spec, evaluate, run);
  ledger.Get(ScanDesigns(spec));
  run.scan_evaluations = ledger.size();
  if (!run.best) {
    run.stop = "no feasible design in the scan";
    run.optimum_evaluations = ledger.size();
  } else {
    run.stop = LocalSearch(spec, spec, ledger, run, *run.best);
    run.optimum_evaluations = ledger.size();
    if (spec.search.front_points > 0) {
      FrontSearches(spec, ledger, run, &Speed, &RequireSpeed);
      FrontSearches(spec, ledger, run, &Margin, &RequireMargin);
    }
  }
  run.pareto_speed = ParetoFront(run.evaluations, &Speed);
  run.pareto_stability = ParetoFront(run.evaluations, &Margin);
  return run;
}

}  // namespace hopsweep::design
