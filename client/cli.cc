#include "client/cli.h"

#include <CLI/CLI.hpp>
#include <ostream>
#include <sstream>

#include "client/command_error.h"
#include "client/commands.h"
#include "client/serve/serve_command.h"
#include "core/spec/spec_error.h"
#include "core/store/where_filter.h"
#include "core/model/validation_error.h"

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
  AnalysisCommand optimum_surface;
  optimum_app->add_option("id", optimum_surface.sweep_id,
                          "a stored sweep: print its optimum surface instead (needs --db)");
  optimum_app->add_option("--db", optimum_surface.db, "results database of the sweep ID");
  optimum_app->add_option("--by", optimum_surface.by,
                          "with ID: best cell per value of these columns, e.g. m,k");
  optimum_app->add_option("--format", optimum_surface.format, "with ID: table | csv | json");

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
  fit_app->add_option("--model", analysis.fit_model, "global | powerlaw | surface (default global)");
  fit_app->add_option("--solver", analysis.solver, "spqr | dense (default spqr, SuiteSparseQR)");
  fit_app->add_option("--lambda", analysis.lambda, "surface smoothing weight >= 0 (default: chosen by GCV)");
  fit_app->add_option("--physics", analysis.physics, "only cells of this model, slip | full (surface default: full)");
  fit_app->add_option("--out", analysis.out, "also write the fit file here (for predict, plot, report)");
  fit_app->add_flag("--json", analysis.json, "print JSON");

  PlotCommand plot;
  CLI::App* plot_app = app.add_subcommand("plot", "Draw one figure of a stored sweep to PNG or SVG");
  plot_app->add_option("id", plot.sweep_id, "sweep id")->required();
  plot_app->add_option("kind", plot.kind, "curves | optimum | errors | motor | surface | residuals")->required();
  plot_app->add_option("--db", plot.db, "results database")->required();
  plot_app->add_option("--out", plot.out, "output file, .png or .svg")->required();
  plot_app->add_option("--fit", plot.fit_path, "fit file from hopsweep fit --out (surface, residuals)");
  plot_app->add_option("--x", plot.x_axis, "heatmap x axis (cell column, e.g. m)");
  plot_app->add_option("--y", plot.y_axis, "heatmap y axis (cell column, e.g. k)");
  plot_app->add_option("--where", plot.where, "select cells, e.g. \"model = 'full'\"");
  ReportCommand report;
  CLI::App* report_app = app.add_subcommand("report", "Write a self-contained HTML report of a sweep");
  report_app->add_option("id", report.sweep_id, "sweep id")->required();
  report_app->add_option("--db", report.db, "results database")->required();
  report_app->add_option("--out", report.out_dir, "output directory (index.html and CSVs)")->required();
  report_app->add_option("--fit", report.fit_path, "fit file from hopsweep fit --out");

  PredictCommand predict;
  CLI::App* predict_app = app.add_subcommand("predict", "theta0,opt predicted by a fit file at one robot");
  predict_app->add_option("--fit", predict.fit_path, "fit file written by `hopsweep fit --out`")->required();
  predict_app->add_option("--m", predict.robot.mass_kg, "body mass, kg (default 10)");
  predict_app->add_option("--k", predict.robot.stiffness_N_per_m, "leg stiffness, N/m (default 10000)");
  predict_app->add_option("--L", predict.robot.leg_length_m, "leg rest length, m (default 0.5)");
  predict_app->add_option("--h", predict.apex_height_m, "apex height, m, > L")->required();
  predict_app->add_option("--g", predict.robot.gravity_m_per_s2, "gravity, m/s^2 (default 9.81)");
  predict_app->add_option("--km", predict.motor.torque_constant_Nm_per_A, "motor torque constant, N m/A (default 0.04)");
  predict_app->add_option("--ge", predict.motor.transmission_rad_per_m, "transmission ratio, rad/m (default 50)");
  predict_app->add_option("--r", predict.motor.resistance_ohm, "motor resistance, ohm (default 4)");
  predict_app->add_flag("--json", predict.json, "print one JSON object");

  serve::ServeCommand serve;
  CLI::App* serve_app = serve::AddServeCommand(app, serve);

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
    if (serve_app->parsed()) return serve::RunServe(serve, out);  // long-running: prints as it goes
    if (sample_app->parsed()) code = RunSample(sample, buffer);
    if (optimum_app->parsed()) {
      if (!optimum_surface.sweep_id.empty()) code = RunSweepOptima(optimum_surface, buffer);
      else if (!optimum_surface.db.empty()) throw CommandError("--db needs a sweep ID: hopsweep optimum ID --db PATH");
      else code = RunOptimum(optimum, buffer);
    }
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
    if (plot_app->parsed()) code = RunPlot(plot, buffer);
    if (report_app->parsed()) code = RunReport(report, buffer);
    if (predict_app->parsed()) code = RunPredict(predict, buffer);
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
