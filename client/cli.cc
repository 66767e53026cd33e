#include "client/cli.h"

#include <CLI/CLI.hpp>
#include <ostream>
#include <sstream>

#include "client/commands.h"
#include "coordinator/spec/spec_error.h"
#include "worker/model/validation_error.h"

namespace hopsweep::client {

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app("hopsweep: energy-optimal gaits of one-legged hopping robots", "hopsweep");
  app.require_subcommand(1);

  SampleCommand sample;
  CLI::App* sample_app = app.add_subcommand("sample", "Solve one passive gait and its energy bill");
  AddRobotOptions(*sample_app, sample.robot);
  sample_app->add_option("--theta0", sample.theta0_deg, "touchdown angle, deg, in (0, 80)")
      ->required();
  sample_app->add_flag("--json", sample.json, "print one JSON object");

  OptimumCommand optimum;
  CLI::App* optimum_app =
      app.add_subcommand("optimum", "Find the energy-optimal theta0 beside the paper's formulas");
  AddRobotOptions(*optimum_app, optimum.robot);
  optimum_app->add_flag("--json", optimum.json, "print one JSON object");

  CurveCommand curve;
  CLI::App* curve_app =
      app.add_subcommand("curve", "e_hat along a theta0 line, as in the paper's Fig. 3");
  AddRobotOptions(*curve_app, curve.robot);
  curve_app->add_option("--from", curve.from_deg, "first theta0, deg (default 5)");
  curve_app->add_option("--to", curve.to_deg, "last theta0, deg (default 30)");
  curve_app->add_option("--step", curve.step_deg, "theta0 step, deg (default 0.5)");
  curve_app->add_flag("--csv", curve.csv, "print CSV with a header row");

  PlanCommand plan;
  CLI::App* plan_app = app.add_subcommand("plan", "Validate a sweep spec; print its size and jobs");
  plan_app->add_option("spec", plan.spec_path, "sweep spec (TOML)")->required();
  plan_app->add_option("--max-points", plan.max_points, "reject grids above this many points");
  plan_app->add_flag("--json", plan.json, "print one JSON object");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  }

  // Each command renders into a buffer first, so a failure never leaves a partial output.
  std::ostringstream buffer;
  try {
    int code = 0;
    if (sample_app->parsed()) code = RunSample(sample, buffer);
    if (optimum_app->parsed()) code = RunOptimum(optimum, buffer);
    if (curve_app->parsed()) code = RunCurve(curve, buffer);
    if (plan_app->parsed()) code = RunPlan(plan, buffer);
    out << buffer.str();
    return code;
  } catch (const model::ValidationError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  } catch (const spec::SpecError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "hopsweep: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace hopsweep::client
