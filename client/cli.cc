#include "client/cli.h"

#include <CLI/CLI.hpp>
#include <ostream>
#include <sstream>

#include "client/command_error.h"
#include "client/commands.h"
#include "coordinator/spec/spec_error.h"
#include "coordinator/store/where_filter.h"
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

  auto add_dds = [](CLI::App* command, DdsOptions& dds) {
    command->add_option("--domain", dds.domain, "DDS domain id (default $HOPSWEEP_DOMAIN or 0)");
    command->add_option("--dds-profile", dds.profile, "Fast DDS XML profile file");
    command->add_option("--timeout", dds.timeout_s, "seconds to wait for the coordinator (default 10)");
  };
  SweepCommand sweep;
  CLI::App* submit_app = app.add_subcommand("submit", "Submit a sweep spec to the coordinator");
  submit_app->add_option("spec", sweep.spec_path, "sweep spec (TOML)")->required();
  submit_app->add_option("--max-points", sweep.max_points, "reject grids above this many points");
  submit_app->add_flag("--json", sweep.json, "print the reply as JSON");
  add_dds(submit_app, sweep.dds);
  CLI::App* watch_app = app.add_subcommand("watch", "Follow a sweep's progress until it ends");
  watch_app->add_option("id", sweep.sweep_id, "sweep id")->required();
  add_dds(watch_app, sweep.dds);
  CLI::App* status_app = app.add_subcommand("status", "Coordinator, workers and sweeps now");
  status_app->add_option("id", sweep.sweep_id, "only this sweep");
  status_app->add_flag("--json", sweep.json, "print JSON");
  add_dds(status_app, sweep.dds);
  CLI::App* list_app = app.add_subcommand("list", "Every sweep with its counts");
  list_app->add_option("--db", sweep.db, "read this database directly (no coordinator)");
  list_app->add_option("--format", sweep.format, "table | csv | json");
  add_dds(list_app, sweep.dds);
  CLI::App* cancel_app = app.add_subcommand("cancel", "Cancel a running sweep");
  cancel_app->add_option("id", sweep.sweep_id, "sweep id")->required();
  add_dds(cancel_app, sweep.dds);
  CLI::App* query_app = app.add_subcommand("query", "A sweep's samples, filtered");
  query_app->add_option("id", sweep.sweep_id, "sweep id")->required();
  query_app->add_option("--where", sweep.where, "filter, e.g. \"model = 'full' and ehat < 6\"");
  query_app->add_option("--format", sweep.format, "table | csv | json");
  query_app->add_option("--db", sweep.db, "read this database directly (no coordinator)");
  add_dds(query_app, sweep.dds);

  RunCommand run;
  CLI::App* run_app = app.add_subcommand(
      "run", "Run a sweep here: embedded coordinator + local workers, then exit");
  run_app->add_option("spec", run.spec_path, "sweep spec (TOML)")->required();
  run_app->add_option("--workers", run.workers, "worker processes (default 2)");
  run_app->add_option("--threads", run.threads_per_worker, "threads per worker (default 1)");
  run_app->add_option("--db", run.db, "results database (default hopsweep.db)");
  run_app->add_option("--max-points", run.max_points, "reject grids above this many points");
  run_app->add_option("--lease", run.lease_s, "job lease before re-issue, s (default 30)");
  add_dds(run_app, run.dds);

  AnalysisCommand analysis;
  CLI::App* errors_app = app.add_subcommand(
      "errors", "Table-1-style errors of the paper's formulas for every cell of a stored sweep");
  errors_app->add_option("id", analysis.sweep_id, "sweep id")->required();
  errors_app->add_option("--db", analysis.db, "results database")->required();
  errors_app->add_option("--format", analysis.format, "table | csv | json");
  errors_app->add_option("--by", analysis.by, "summarise per value of this column (e.g. h)");
  CLI::App* fit_app = app.add_subcommand("fit", "Fit a correction factor to a stored sweep's optima");
  fit_app->add_option("id", analysis.sweep_id, "sweep id")->required();
  fit_app->add_option("--db", analysis.db, "results database")->required();
  fit_app->add_option("--model", analysis.fit_model, "global | powerlaw (default global)");
  fit_app->add_option("--solver", analysis.solver, "spqr | dense (default spqr, SuiteSparseQR)");
  fit_app->add_flag("--json", analysis.json, "print JSON");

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
    if (submit_app->parsed()) code = RunSubmit(sweep, buffer);
    if (watch_app->parsed()) code = RunWatch(sweep, buffer);
    if (status_app->parsed()) code = RunStatus(sweep, buffer);
    if (list_app->parsed()) code = RunList(sweep, buffer);
    if (cancel_app->parsed()) code = RunCancel(sweep, buffer);
    if (query_app->parsed()) code = RunQuery(sweep, buffer);
    if (run_app->parsed()) code = RunSweep(run, buffer);
    if (errors_app->parsed()) code = RunErrors(analysis, buffer);
    if (fit_app->parsed()) code = RunFit(analysis, buffer);
    out << buffer.str();
    return code;
  } catch (const model::ValidationError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  } catch (const spec::SpecError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  } catch (const CommandError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  } catch (const store::FilterError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  } catch (const store::StoreError& e) {
    err << "hopsweep: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "hopsweep: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace hopsweep::client
