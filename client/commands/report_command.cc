#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>

#include "client/analysis/cell_optima.h"
#include "client/analysis/fits.h"
#include "client/cli/command_error.h"
#include "client/commands/analysis_commands.h"
#include "client/commands/stored_rows.h"
#include "client/commands/stored_sweep.h"
#include "client/output/result_printer.h"
#include "core/spec/spec_error.h"
#include "core/store/results_store.h"
#include "core/store/where_filter.h"
#include "core/model/analytic.h"
#include "core/model/validation_error.h"

// hopsweep report: one self-contained HTML page (tables, fits, plots as base64 PNG data URIs)
// and the CSVs behind it. Tables come from the same commands and functions as `errors`, `fit`,
// `query` and `plot`; nothing is computed twice in a different way.

namespace hopsweep::client {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string Escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string Base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string out(Encoder(bytes.begin()), Encoder(bytes.end()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw CommandError("cannot write " + path.string());
}

// Splits simple CSV (our own RowPrinter output: numbers and plain words) into cells; a quoted
// cell keeps its commas.
std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char ch = line[i];
      if (ch == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') { cells.back() += '"'; ++i; }
      else if (ch == '"') quoted = !quoted;
      else if (ch == ',' && !quoted) cells.emplace_back();
      else cells.back() += ch;
    }
    rows.push_back(cells);
  }
  return rows;
}

// Whitespace-aligned table text (RowPrinter's table format) into cells.
std::vector<std::vector<std::string>> ParseTable(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::vector<std::string> cells{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    if (!cells.empty()) rows.push_back(cells);
  }
  return rows;
}

// Numbers shortened to 5 significant digits for reading; the CSVs keep every digit.
std::string Short(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size()) return cell;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.5g", v);
  return buffer;
}

std::string HtmlTable(const std::vector<std::vector<std::string>>& rows) {
  if (rows.empty()) return "<p>(empty)</p>\n";
  std::string html = "<table>\n<tr>";
  for (const std::string& h : rows[0]) html += "<th>" + Escape(h) + "</th>";
  html += "</tr>\n";
  for (std::size_t r = 1; r < rows.size(); ++r) {
    html += "<tr>";
    for (const std::string& cell : rows[r]) html += "<td>" + Escape(Short(cell)) + "</td>";
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string Note(const std::string& text) { return "<p class=\"note\">" + Escape(text) + "</p>\n"; }

// Runs a command into a string; a rejected input becomes a note instead of a failed report.
std::optional<std::string> Capture(const std::function<int(std::ostream&)>& run, std::string& why) {
  std::ostringstream out;
  try {
    run(out);
    return out.str();
  } catch (const UserError& e) {
    why = e.what();
  }
  return std::nullopt;
}

std::vector<std::vector<std::string>> OptimaRows(const std::vector<analysis::CellOptimum>& optima) {
  std::vector<std::string> header = {"model", "m", "k", "L", "h", "b", "km", "ge", "r", "vmax",
                                     "theta0_grid_deg", "theta0_opt_deg", "ehat_min", "error_bound_deg",
                                     "on_edge", "motor_limited", "points"};
  std::vector<std::vector<std::string>> rows = {header};
  for (const auto& o : optima) {
    std::vector<std::string> row;
    for (std::size_t i = 0; i < 10; ++i) row.push_back(analysis::CellText(o, header[i]));
    for (double v : {o.theta0_grid_deg, o.theta0_opt_deg, o.ehat_min, o.error_bound_deg}) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.10g", v);
      row.push_back(buffer);
    }
    row.push_back(o.on_edge ? "yes" : "no");
    row.push_back(o.motor_limited ? "yes" : "no");
    row.push_back(std::to_string(o.points));
    rows.push_back(row);
  }
  return rows;
}

std::string Csv(const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream out;
  RowPrinter printer(RowFormat::kCsv, rows[0], out);
  for (std::size_t r = 1; r < rows.size(); ++r) printer.Row(nlohmann::ordered_json(rows[r]));
  printer.Finish();
  return out.str();
}

std::string FitsSection(const std::vector<analysis::CellOptimum>& optima) {
  const std::vector<analysis::FitPoint> points = analysis::FitPointsOf(optima);  // as `hopsweep fit` builds them
  std::string html = "<h2>Correction-factor fits (SuiteSparseQR)</h2>\n" +
                     Note("Against the prefactor-free (m g h_d/(k L²))^(1/4), over " +
                          std::to_string(points.size()) + " cells; the paper's Eq. (41) uses 1.2.");
  auto solver = analysis::LeastSquaresSolver::Create(analysis::LeastSquaresSolver::Kind::kSuiteSparseQR);
  for (const auto& [name, fitter] : {std::pair{"global", &analysis::FitGlobalFactor}, std::pair{"powerlaw", &analysis::FitPowerLaw}}) {
    html += "<h3>" + std::string(name) + "</h3>\n";
    try {
      const analysis::Fit fit = fitter(points, *solver);
      std::vector<std::vector<std::string>> rows = {{"coefficient", "value", "stderr"}};
      for (std::size_t j = 0; j < fit.names.size(); ++j) {
        char v[32], e[32];
        std::snprintf(v, sizeof v, "%.6g", fit.values[j]);
        std::snprintf(e, sizeof e, "%.2g", fit.stderrs[j]);
        rows.push_back({fit.names[j], v, e});
      }
      html += HtmlTable(rows);
      char line[160];
      std::snprintf(line, sizeof line, "relative residual of theta0,opt: rms %.3g %%, max %.3g %%",
                    100 * fit.rms_relative_residual, 100 * fit.max_abs_relative_residual);
      html += Note(line);
      for (const std::string& d : fit.dropped) html += Note("not fitted: " + d);
    } catch (const analysis::FitError& e) {
      html += Note(std::string("not fitted: ") + e.what());
    }
  }
  return html;
}

class PlotEmbedder {
 public:
  PlotEmbedder(const ReportCommand& c, fs::path scratch) : c_(c), scratch_(std::move(scratch)) {}

  // One plot as an <img> with a data URI, or a note saying why it is not drawn.
  std::string Embed(const std::string& kind, const std::string& where, const std::string& fit, const std::string& caption) {
    PlotCommand p;
    p.sweep_id = c_.sweep_id;
    p.kind = kind;
    p.db = c_.db;
    p.fit_path = fit;
    p.where = where;
    p.out = (scratch_ / (kind + std::to_string(count_++) + ".png")).string();
    std::string why;
    if (!Capture([&](std::ostream& o) { return RunPlot(p, o); }, why)) return Note(caption + ": not drawn: " + why);
    return "<figure><img alt=\"" + Escape(caption) + "\" src=\"data:image/png;base64," + Base64(ReadFile(p.out)) +
           "\"><figcaption>" + Escape(caption) + "</figcaption></figure>\n";
  }

 private:
  const ReportCommand& c_;
  fs::path scratch_;
  int count_ = 0;
};

// A fit file as JSON, parsed once for every use the report makes of it; discarded when malformed.
nlohmann::json ParseFitFile(const std::string& path) { return nlohmann::json::parse(ReadFile(path), nullptr, false); }

// The summary of the fit file `j` (parsed from `path`) as a table, then its surface and residual plots.
std::string FitFileSection(const nlohmann::json& j, const std::string& path, PlotEmbedder& plots) {
  if (!j.is_object()) return Note("fit file " + path + " is not JSON");
  auto text = [](const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); };
  std::vector<std::vector<std::string>> rows = {{"field", "value"}};
  for (const char* key : {"fit", "sweep_id", "solver", "against", "cells", "rms_relative_residual", "max_abs_relative_residual"}) {
    if (j.contains(key)) rows.push_back({key, text(j[key])});
  }
  for (const auto& coefficient : j.value("coefficients", nlohmann::json::array())) {
    rows.push_back({text(coefficient.value("name", nlohmann::json("?"))),
                    text(coefficient.value("value", nlohmann::json())) + " +- " + text(coefficient.value("stderr", nlohmann::json()))});
  }
  if (j.contains("surface") && j["surface"].is_object()) {
    for (const char* key : {"physics_model", "lambda", "lambda_chosen_by", "gcv_score", "effective_dof", "loo_rms_relative"}) {
      if (j["surface"].contains(key)) rows.push_back({std::string("surface.") + key, text(j["surface"][key])});
    }
  }
  for (const auto& d : j.value("dropped_terms", nlohmann::json::array())) rows.push_back({"dropped", text(d)});
  std::string html = HtmlTable(rows);
  if (j.value("fit", "") == "surface") html += plots.Embed("surface", "", path, "fitted correction surface");
  html += plots.Embed("residuals", "", path, "residuals of the fit");
  return html;
}

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
    "table{border-collapse:collapse;font-size:0.85em;margin:0.5em 0}"
    "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#eee}"
    "pre{background:#f6f6f6;padding:0.5em;overflow-x:auto}img{max-width:100%}"
    ".note{color:#555;font-style:italic}figure{margin:1em 0}";

}  // namespace

Registered AddReport(CLI::App& sub) {
  auto c = std::make_shared<ReportCommand>();
  AddStoredSweepOptions(sub, c->sweep_id, c->db);
  sub.add_option("--out", c->out_dir, "output directory (index.html and CSVs)")->required();
  sub.add_option("--fit", c->fit_path, "fit file from hopsweep fit --out");
  return Bind(c, RunReport);
}

int RunReport(const ReportCommand& c, std::ostream& out) {
  if (c.db.empty()) throw CommandError("report reads the results database: give --db PATH");
  if (c.out_dir.empty()) throw CommandError("report: give --out DIR");
  store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
  const std::optional<store::SweepRow> sweep = store.Sweep(c.sweep_id);
  if (!sweep) throw CommandError("unknown sweep id " + c.sweep_id + " (not in " + c.db + ")");
  if (!c.fit_path.empty() && !fs::is_regular_file(c.fit_path)) throw CommandError("cannot read fit file " + c.fit_path);
  const fs::path dir(c.out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw CommandError("cannot create report directory " + c.out_dir + (ec ? ": " + ec.message() : ": not a directory"));
  }
  const fs::path scratch = dir / ".report-plots";
  fs::create_directories(scratch, ec);
  if (ec) throw CommandError("cannot write in report directory " + c.out_dir + ": " + ec.message());

  const store::SweepCounts counts = store.Counts(c.sweep_id);
  const std::vector<analysis::CellOptimum> optima = analysis::CellOptima(store, c.sweep_id);
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>hopsweep report " +
                     Escape(c.sweep_id) + "</title><style>" + kStyle + "</style></head><body>\n";
  html += "<h1>Sweep " + Escape(c.sweep_id) + "</h1>\n";
  html += HtmlTable({{"id", "name", "state", "points", "done", "without gait", "gait cells"},
                     {sweep->id, sweep->name, std::string(protocol::Name(sweep->state)), std::to_string(sweep->total), std::to_string(counts.done),
                      std::to_string(counts.failed), std::to_string(optima.size())}});
  if (!sweep->message.empty()) html += Note(sweep->message);
  html += "<h2>Spec</h2>\n<pre>" + Escape(sweep->spec_text) + "</pre>\n";

  // samples.csv: exactly `hopsweep query ID --db DB --format csv`.
  std::ostringstream samples;
  PrintStoredSamples(c.db, c.sweep_id, "", RowFormat::kCsv, samples);
  WriteFile(dir / "samples.csv", samples.str());

  const auto optima_rows = OptimaRows(optima);
  WriteFile(dir / "optima.csv", Csv(optima_rows));
  std::vector<std::string> files = {"optima.csv", "samples.csv"};
  if (optima.empty()) {
    html += "<h2>Optima</h2>\n" + Note("This sweep has no cell with a gait: no optima, errors, fits or plots.");
    WriteFile(dir / "errors.csv", "");
  } else {
    html += "<h2>Per-cell optima</h2>\n" +
            Note("theta0_opt: best grid point refined by the parabola through its neighbours; with V_max, "
                 "motor-feasible points only.") + HtmlTable(optima_rows);
    AnalysisCommand errors;
    errors.sweep_id = c.sweep_id;
    errors.db = c.db;
    errors.format = "csv";
    std::string why;
    html += "<h2>Errors of the paper's formulas (cf. Table 1)</h2>\n";
    if (const auto csv = Capture([&](std::ostream& o) { return RunErrors(errors, optima, o); }, why)) {
      WriteFile(dir / "errors.csv", *csv);
      html += Note("s = (theta_num - theta_formula)/theta_num, in %.") + HtmlTable(ParseCsv(*csv));
      std::set<std::string> heights;
      for (const auto& o : optima) heights.insert(analysis::CellText(o, "h"));
      for (const std::string& by : heights.size() > 1 ? std::vector<std::string>{"", "h"} : std::vector<std::string>{""}) {
        errors.format = "table";
        errors.by = by;
        if (const auto table = Capture([&](std::ostream& o) { return RunErrors(errors, optima, o); }, why)) {
          const auto at = table->find("summary of s");
          if (at == std::string::npos) continue;
          const std::string rest = table->substr(table->find('\n', at) + 1);
          html += "<h3>Summary of s (%)" + Escape(by.empty() ? "" : " by " + by) + "</h3>\n" + HtmlTable(ParseTable(rest));
        }
      }
    } else {
      WriteFile(dir / "errors.csv", "");
      html += Note("not computed: " + why);
    }
    files.push_back("errors.csv");
    html += FitsSection(optima);

    // Plots; a heatmap over cells needs the other columns fixed, so it is drawn per physics model.
    PlotEmbedder plots(c, scratch);
    std::set<std::string> models;
    bool motor = false;
    for (const auto& o : optima) {
      models.insert(analysis::ModelName(o));
      motor = motor || o.motor_limited;
    }
    html += "<h2>Plots</h2>\n";
    for (const std::string& m : models) {
      const std::string where = models.size() > 1 ? "model = '" + m + "'" : "";
      const std::string tag = models.size() > 1 ? " (model " + m + ")" : "";
      html += plots.Embed("curves", where, "", "e_hat vs theta0 per cell, optimum marked" + tag);
      if (motor) html += plots.Embed("motor", where, "", "motor-limited optimum, infeasible region shaded" + tag);
      html += plots.Embed("optimum", where, "", "theta0,opt over two cell axes with Eq. (41) contours" + tag);
      html += plots.Embed("errors", where, "", "relative error s of Eq. (41)" + tag);
    }
    // The correction surface: the given fit file, else one fitted now (when the cells allow).
    std::string fit_path = c.fit_path;
    nlohmann::json fit_json;
    html += "<h2>Correction surface</h2>\n";
    if (fit_path.empty()) {
      AnalysisCommand fit;
      fit.sweep_id = c.sweep_id;
      fit.db = c.db;
      fit.fit_model = "surface";
      fit.out = (scratch / "surface-fit.json").string();
      if (Capture([&](std::ostream& o) { return RunFit(fit, optima, o); }, why)) {
        fit_json = ParseFitFile(fit.out);
        if (fit_json.is_object() && fit_json.contains("surface") &&
            fit_json["surface"].value("axes", nlohmann::json::array()).size() >= 2) {
          fit_path = fit.out;
          fs::copy_file(fit.out, dir / "surface-fit.json", fs::copy_options::overwrite_existing, ec);
          if (!ec) files.push_back("surface-fit.json");
          html += Note("Fitted for this report: hopsweep fit ID --model surface (lambda by GCV), saved as surface-fit.json.");
        } else {
          html += Note("no surface: the cells vary in fewer than two of m, k, L, h.");
        }
      } else {
        html += Note("no surface: " + why);
      }
    } else {
      fit_json = ParseFitFile(fit_path);
      html += Note("From " + c.fit_path + ".");
    }
    if (!fit_path.empty()) html += FitFileSection(fit_json, fit_path, plots);
  }
  html += "<h2>Files</h2>\n<ul>";
  for (const std::string& f : files) html += "<li>" + Escape(f) + "</li>";
  html += "</ul>\n</body></html>\n";
  WriteFile(dir / "index.html", html);
  fs::remove_all(scratch, ec);
  out << "wrote " << (dir / "index.html").string() << " (" << optima.size() << " cells) and ";
  for (std::size_t i = 0; i < files.size(); ++i) out << (i ? ", " : "") << files[i];
  out << "\n";
  return 0;
}

}  // namespace hopsweep::client
