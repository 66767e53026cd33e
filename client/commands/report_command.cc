#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "client/analysis/fit_file.h"
#include "client/analysis/fit_run.h"
#include "client/cli/command_error.h"
#include "client/commands/analysis_commands.h"
#include "client/commands/stored_rows.h"
#include "client/design/design_figure_data.h"
#include "client/design/design_json.h"
#include "client/design/design_table.h"
#include "client/commands/stored_sweep.h"
#include "client/report/design_section.h"
#include "client/report/figures.h"
#include "client/report/html.h"
#include "client/report/report_data.h"
#include "client/report/tables.h"
#include "core/store/results_store.h"

// hopsweep report: one self-contained HTML page (tables, fits, plots as base64 PNG data URIs)
// and the CSVs behind it, all rendered from the structs `errors`, `fit`, `query` and `plot`
// compute; nothing is computed twice in a different way, and nothing printed is read back.

namespace hopsweep::client {
namespace {

namespace fs = std::filesystem;

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw CommandError("cannot write " + path.string());
}

// DIR (the figures are drawn in memory: nothing but the report's own files is written).
fs::path MakeDirectories(const std::string& out_dir) {
  const fs::path dir(out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw CommandError("cannot create report directory " + out_dir + (ec ? ": " + ec.message() : ": not a directory"));
  }
  return dir;
}

// The correction surface: the given fit file, else one fitted now (when the cells allow), saved
// as DIR/surface-fit.json.
std::string SurfaceSection(const ReportCommand& c, const report::ReportData& data, const fs::path& dir,
                           report::FigureEmbedder& figures, std::vector<std::string>& files) {
  using report::Note;
  const std::string html = report::Heading(2, "Correction surface");
  if (!c.fit_path.empty()) {
    try {
      const analysis::FitFile fit = analysis::ReadFitFile(c.fit_path);
      return html + Note("From " + c.fit_path + ".") + report::FitFileSection(data, fit, c.fit_path, figures);
    } catch (const analysis::FitFileError& e) {
      return html + Note("From " + c.fit_path + ".") + Note(e.what());
    }
  }
  analysis::FitOptions fit;
  fit.sweep_id = c.sweep_id;
  fit.database = c.db;
  fit.model = analysis::FitModel::kSurface;
  try {
    const analysis::SurfaceFitRun run = analysis::FitSurface(fit, data.optima);
    if (run.file.surface->surface.axes.size() < 2) return html + Note("no surface: the cells vary in fewer than two of m, k, L, h.");
    const fs::path saved = dir / "surface-fit.json";
    analysis::WriteFitFile(saved.string(), run.file);
    files.push_back("surface-fit.json");
    return html + Note("Fitted for this report: hopsweep fit ID --model surface (lambda by GCV), saved as surface-fit.json.") +
           report::FitFileSection(data, run.file, saved.string(), figures);
  } catch (const UserError& e) {
    return html + Note(std::string("no surface: ") + e.what());
  }
}

// Everything below the spec: optima, errors, fits, figures and the surface.
std::string AnalysisSections(const ReportCommand& c, const report::ReportData& data, const fs::path& dir,
                             std::vector<std::string>& files) {
  if (data.optima.empty()) {
    WriteFile(dir / "errors.csv", "");
    return report::Heading(2, "Optima") + report::Note("This sweep has no cell with a gait: no optima, errors, fits or plots.");
  }
  std::string errors_csv;
  std::string html = report::OptimaSection(data.optima) + report::ErrorsSection(data.optima, errors_csv);
  WriteFile(dir / "errors.csv", errors_csv);
  files.push_back("errors.csv");
  report::FigureEmbedder figures(dir);  // each figure also as dir/figures/figNN.svg + .csv
  html += report::FitsSection(data.optima) + report::PlotsSection(data, figures);
  return html + SurfaceSection(c, data, dir, figures, files);
}

// A stored design's page (docs/design.md): the best design, its fronts and convergence.
int RunDesignReport(const ReportCommand& c, store::ResultsStore& store, std::ostream& out) {
  const design::StoredDesign d = LoadDesign(store, c.sweep_id);
  const fs::path dir = MakeDirectories(c.out_dir);
  const nlohmann::json j = design::DesignRunToJson(d.spec, d.run);
  const report::DesignReport r{d.row.id, d.row.name, design::DesignSummary(d.spec, d.run),
                               design::BestDesignRows(d.spec, d.run), design::NoFeasibleMessage(d.run),
                               design::ParetoDataOf(d, true), design::ParetoDataOf(d, false),
                               design::ConvergenceDataOf(d)};
  WriteFile(dir / "design.json", j.dump(1) + "\n");
  report::FigureEmbedder figures(dir);  // each figure also as dir/figures/figNN.svg + .csv
  WriteFile(dir / "index.html", report::Page(c.sweep_id, report::DesignSection(r, figures), {"design.json"}));
  out << "wrote " << (dir / "index.html").string() << " (design, " << d.run.evaluations.size()
      << " evaluations) and design.json\n";
  return 0;
}

}  // namespace

Registered AddReport(CLI::App& sub) {
  auto c = std::make_shared<ReportCommand>();
  AddStoredSweepOptions(sub, c->sweep_id, c->db);
  sub.add_option("--out", c->out_dir, "output directory (index.html and CSVs)")->required();
  sub.add_option("--fit", c->fit_path, "fit file from hopsweep fit --out");
  return Bind(c, RunReport);
}

int RunReport(const ReportCommand& c, std::ostream& out) {
  RequireDatabase(c.db, "report");
  if (c.out_dir.empty()) throw CommandError("report: give --out DIR");
  store::ResultsStore store(c.db, store::ResultsStore::Access::kRead);
  if (store.Design(c.sweep_id)) return RunDesignReport(c, store, out);
  const report::ReportData data = report::LoadReportData(store, c.db, c.sweep_id);
  if (!c.fit_path.empty() && !fs::is_regular_file(c.fit_path)) throw CommandError("cannot read fit file " + c.fit_path);
  const fs::path dir = MakeDirectories(c.out_dir);

  std::ostringstream samples;  // exactly `hopsweep query ID --db DB --format csv`
  PrintStoredSamples(store, c.sweep_id, "", RowFormat::kCsv, samples);
  WriteFile(dir / "samples.csv", samples.str());
  WriteFile(dir / "optima.csv", report::OptimaCsv(data.optima));
  std::vector<std::string> files = {"optima.csv", "samples.csv"};
  const std::string sections = report::SummarySection(data) + AnalysisSections(c, data, dir, files);
  WriteFile(dir / "index.html", report::Page(c.sweep_id, sections, files));
  out << "wrote " << (dir / "index.html").string() << " (" << data.optima.size() << " cells) and ";
  for (std::size_t i = 0; i < files.size(); ++i) out << (i ? ", " : "") << files[i];
  out << "\n";
  return 0;
}

}  // namespace hopsweep::client
