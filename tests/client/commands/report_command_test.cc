#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "client/cli/cli.h"
#include "core/spec/point_key.h"
#include "core/spec/sweep_spec.h"
#include "core/store/results_store.h"
#include "tests/client/sweep_rows.h"
#include "tests/scratch_dir.h"
#include "tests/test_tolerances.h"
#include "core/model/analytic.h"
#include "core/model/sample_fields.h"

// `hopsweep plot` and `hopsweep report` on small databases written here through ResultsStore,
// with made-up but well-shaped results: e_hat a parabola in theta0 around 1.2 x the
// prefactor-free optimum, and (Fig. 6 spec) a peak voltage rising with theta0.

namespace hopsweep::client {
namespace {

using hopsweep::testing::kDeg;
using hopsweep::testing::ScratchDir;
namespace fs = std::filesystem;

constexpr double kVoltsPerDeg = 2.0;  // made-up v_peak slope; V_max = 48 V is crossed at 24 deg
constexpr double kVoltsAtZero = 0.0;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Rows of one of our CSVs (numbers and plain words, no quoting) by column name.
std::vector<std::map<std::string, std::string>> CsvRows(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// The optimum WriteSweep plants for a cell: 1.2 x (m g h_d / (k L^2))^(1/4), deg.
double PlantedOptimumDeg(const std::map<std::string, std::string>& row) {
  model::RobotParams robot;
  robot.mass_kg = std::stod(row.at("m"));
  robot.stiffness_N_per_m = std::stod(row.at("k"));
  robot.leg_length_m = std::stod(row.at("L"));
  return model::kPrefactorEq41 * *model::PrefactorFreeOptimum(robot, std::stod(row.at("h"))) / kDeg;
}

// optima.csv prints 10 significant digits; the refinement itself is exact to ~1e-12 deg (the
// parabola through three points of an exact parabola, see analysis/cell_optima_test.cc).
constexpr double kPrintedTenDigits = 1e-9;
// s = 100 (theta - theta_formula) / theta of angles exact to ~1e-12 relative (errors.csv prints
// 12 digits): 1e-10 % points; 1e-8 bounds it.
constexpr double kPlantedS = 1e-8;

std::size_t Lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

// With stability, the planted apex eigenvalue falls linearly through +1 at this multiple of the
// planted optimum: 1.2 x 1.1 = 1.32 x the prefactor-free angle, self-stable above it.
constexpr double kStableFromOverOptimum = 1.1;
double PlantedEigenvalue(double theta_deg, double opt_deg) { return 1.0 + (kStableFromOverOptimum * opt_deg - theta_deg) / 10.0; }

// Writes every point of examples/<spec> as sweep `id`; `gait` false stores "no_periodic_gait"
// everywhere; `stability` plants PlantedEigenvalue (else lambda = 1, never self-stable).
void WriteSweep(const std::string& db, const std::string& id, const std::string& spec_file, bool gait = true,
                bool stability = false) {
  const spec::SweepSpec spec = spec::LoadSpecFile(std::string(HOPSWEEP_SOURCE_DIR) + "/examples/" + spec_file, {});
  store::ResultsStore store(db, store::ResultsStore::Access::kWrite);
  store.CreateSweep(testing::DoneSweepRow(id, spec));
  std::vector<store::RecordedSample> batch;
  for (std::uint64_t idx = 0; idx < spec.total_points; ++idx) {
    const spec::Point point = spec::PointAt(spec, idx);
    store::RecordedSample s;
    s.idx = idx;
    s.params = point.params;
    s.gait = point.gait;
    const double theta_deg = point.gait.touchdown_angle_rad / kDeg;
    const double opt_deg = model::kPrefactorEq41 * *model::PrefactorFreeOptimum(point.params.robot, point.gait.apex_height_m) / kDeg;
    const double v_peak = kVoltsAtZero + kVoltsPerDeg * theta_deg;
    const auto vmax = point.params.motor.max_voltage_V;
    const bool saturates = vmax && v_peak > *vmax;
    s.status = !gait ? model::SampleStatus::kNoPeriodicGait
               : saturates ? model::SampleStatus::kMotorSaturates : model::SampleStatus::kOk;
    s.message = s.status == model::SampleStatus::kOk ? "" : "made up";
    s.values.assign(model::SampleFields().size(), 1.0);
    s.values[model::SampleFieldIndex("ehat")] = 5.0 + 0.01 * (theta_deg - opt_deg) * (theta_deg - opt_deg);
    s.values[model::SampleFieldIndex("v_peak")] = v_peak;
    s.values[model::SampleFieldIndex("feasible_stance")] = saturates ? 0.0 : 1.0;
    s.values[model::SampleFieldIndex("feasible_td")] = saturates ? 0.0 : 1.0;
    if (stability) {
      const double lambda = PlantedEigenvalue(theta_deg, opt_deg);
      s.values[model::SampleFieldIndex("apex_eigenvalue")] = lambda;
      s.values[model::SampleFieldIndex("self_stable")] = std::abs(lambda) < 1.0 ? 1.0 : 0.0;
    }
    s.wall_time_us = 1.0;
    batch.push_back(s);
  }
  store.Record(id, {"worker-1", "host", "test"}, batch);
}

struct Result {
  int code;
  std::string out, err;
};

Result Cli(std::vector<std::string> args) {
  args.insert(args.begin(), "hopsweep");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = RunCli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

class PlotReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = dir_.path() + "/sweeps.db";
    WriteSweep(db_, "t1", "paper-table1.toml");
    WriteSweep(db_, "f6", "paper-fig6.toml");
  }
  ScratchDir dir_;
  std::string db_;
};

// A PNG file with a drawn page: the PNG signature, and over 5000 bytes (a plot with axes, text
// and curves compresses to tens of kB, a blank or broken page to a few hundred bytes: plot_test.cc).
void ExpectDrawnPng(const std::string& path) {
  const std::string png = ReadFile(path);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  EXPECT_GT(png.size(), 5000u) << path;
}

TEST_F(PlotReportTest, EveryDataPlotKindWritesAPng) {
  const std::vector<std::vector<std::string>> plots = {
      {"plot", "t1", "curves", "--db", db_, "--out", dir_.path() + "/curves.png", "--where", "model = 'full'"},
      {"plot", "t1", "optimum", "--db", db_, "--out", dir_.path() + "/optimum.png", "--where", "model = 'full'"},
      {"plot", "t1", "errors", "--db", db_, "--out", dir_.path() + "/errors.svg", "--where", "model = 'slip'", "--x", "k", "--y", "m"},
      {"plot", "f6", "motor", "--db", db_, "--out", dir_.path() + "/motor.png"}};
  for (const auto& args : plots) {
    const Result r = Cli(args);
    ASSERT_EQ(r.code, 0) << args[2] << ": " << r.err;
    EXPECT_NE(r.out.find("wrote"), std::string::npos);
  }
  for (const char* png : {"/curves.png", "/optimum.png", "/motor.png"}) ExpectDrawnPng(dir_.path() + png);
  EXPECT_NE(ReadFile(dir_.path() + "/errors.svg").find("<svg"), std::string::npos);
}

// The boundary of a linear |lambda| - 1 interpolated linearly is exact up to round-off (~1e-13
// deg); the CSV prints 12 significant digits, so 1e-10 relative bounds both.
constexpr double kPlantedBoundaryRelative = 1e-10;

TEST_F(PlotReportTest, StoredOptimaAppendTheStableColumns) {
  WriteSweep(db_, "st", "paper-table1.toml", true, true);
  Result r = Cli({"optimum", "st", "--db", db_, "--format", "csv"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string header = r.out.substr(0, r.out.find('\n'));
  // The columns before them keep their places.
  const std::string before = "theta0_opt_deg,ehat_min,error_bound_deg,on_edge,active_constraint,search,points";
  EXPECT_NE(header.find(before + ",theta0_stable_from_deg,theta0_opt_stable_deg,ehat_opt_stable,stable_premium_pct"),
            std::string::npos) << header;
  EXPECT_EQ(header.size(), header.find("stable_premium_pct") + std::string("stable_premium_pct").size());
  const std::vector<std::map<std::string, std::string>> rows = CsvRows(r.out);
  ASSERT_EQ(rows.size(), 12u);
  for (const auto& row : rows) {
    const double from = kStableFromOverOptimum * PlantedOptimumDeg(row);
    EXPECT_NEAR(std::stod(row.at("theta0_stable_from_deg")), from, kPlantedBoundaryRelative * from);
    // The cheapest stable grid point is the first 0.5 deg grid point at or above the boundary.
    const double opt_stable = std::stod(row.at("theta0_opt_stable_deg"));
    EXPECT_GE(opt_stable, from);
    EXPECT_LT(opt_stable, from + 0.5);
    // The planted e_hat is 5 + 0.01 (theta0 - opt)^2, whose refined minimum is 5 exactly: the
    // premium of the cheapest stable grid point is 100 x 0.01 (opt_stable - opt)^2 / 5 %. Both
    // angles print 10 significant digits (~1e-8 deg of ~1.5 deg differences): 1e-6 relative.
    const double opt = PlantedOptimumDeg(row);
    const double premium = 0.2 * (opt_stable - opt) * (opt_stable - opt);
    EXPECT_NEAR(std::stod(row.at("stable_premium_pct")), premium, 1e-6 * premium);
  }
  // A sweep without eigenvalues has the columns, empty.
  r = Cli({"optimum", "t1", "--db", db_, "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_TRUE(json[0].contains("stable_premium_pct"));
  EXPECT_TRUE(json[0]["stable_premium_pct"].is_null());
  EXPECT_TRUE(json[0]["theta0_stable_from_deg"].is_null());
  // errors reads the same optima and still works.
  EXPECT_EQ(Cli({"errors", "st", "--db", db_}).code, 0);
}

TEST_F(PlotReportTest, FitOfTheStableBoundaryFindsThePlantedFactor) {
  WriteSweep(db_, "st", "paper-table1.toml", true, true);
  Result r = Cli({"fit", "st", "--db", db_, "--target", "stable_from", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["target"], "stable_from");
  EXPECT_EQ(json["cells"], 12);
  const double planted = model::kPrefactorEq41 * kStableFromOverOptimum;
  EXPECT_NEAR(json["c"].get<double>(), planted, kPlantedBoundaryRelative * planted);
  EXPECT_LT(json["max_abs_relative_residual"].get<double>(), kPlantedBoundaryRelative);
  // The power law of the same boundary, and the table's residual line for comparing the two.
  r = Cli({"fit", "st", "--db", db_, "--target", "stable_from", "--model", "powerlaw"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("fit powerlaw of theta0,stable_from over 12 cells"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("relative residual of theta0,stable_from: rms"), std::string::npos) << r.out;
  // The cheapest stable gait sits within a grid step above the boundary: c within 0.5 deg / 14 deg.
  r = Cli({"fit", "st", "--db", db_, "--target", "opt_stable", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  json = nlohmann::json::parse(r.out);
  EXPECT_GT(json["c"].get<double>(), planted);
  EXPECT_LT(json["c"].get<double>(), planted * (1 + 0.5 / 14));
}

TEST_F(PlotReportTest, FitOfAStableTargetWithoutBoundariesIsRefused) {
  Result r = Cli({"fit", "t1", "--db", db_, "--target", "stable_from"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("target = stable_from"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no cell of sweep t1 has a stability boundary"), std::string::npos) << r.err;
  r = Cli({"fit", "t1", "--db", db_, "--target", "stable"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("opt|stable_from|opt_stable"), std::string::npos) << r.err;
  r = Cli({"fit", "t1", "--db", db_, "--target", "stable_from", "--model", "surface"});
  EXPECT_EQ(r.code, 2);
}

TEST_F(PlotReportTest, PremiumPlotAndReportOfAStabilitySweep) {
  WriteSweep(db_, "st", "paper-table1.toml", true, true);
  const std::string png = dir_.path() + "/premium.png";
  Result r = Cli({"plot", "st", "premium", "--db", db_, "--out", png, "--where", "model = 'full'"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(fs::file_size(png), 5000u);  // a drawn page, not an empty one (see plot_test.cc)
  ExpectDrawnPng(png);
  r = Cli({"plot", "st", "curves", "--db", db_, "--out", dir_.path() + "/curves.png", "--where", "model = 'full'"});
  ASSERT_EQ(r.code, 0) << r.err;
  ExpectDrawnPng(dir_.path() + "/curves.png");
  // Without eigenvalues there is no premium to draw.
  r = Cli({"plot", "t1", "premium", "--db", db_, "--out", dir_.path() + "/none.png", "--where", "model = 'full'"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no selected cell has a self-stable gait"), std::string::npos) << r.err;
  const std::string out = dir_.path() + "/report";
  r = Cli({"report", "st", "--db", db_, "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = ReadFile(out + "/index.html");
  EXPECT_EQ(Count(html, "<figcaption>premium of the cheapest self-stable gait"), 2u);  // one per model
  EXPECT_EQ(html.find("not drawn"), std::string::npos);
}

TEST_F(PlotReportTest, BadKindAxisOrUnfixedColumnExitsTwoAndWritesNothing) {
  const std::string out = dir_.path() + "/bad.png";
  Result r = Cli({"plot", "t1", "histogram", "--db", db_, "--out", out});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("kind = histogram"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("curves|optimum|errors|motor|surface|residuals"), std::string::npos) << r.err;
  r = Cli({"plot", "t1", "optimum", "--db", db_, "--out", out, "--x", "mass", "--where", "model = 'full'"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--x = mass"), std::string::npos) << r.err;
  r = Cli({"plot", "t1", "optimum", "--db", db_, "--out", out});  // model takes two values
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("column model takes 2 values (full, slip)"), std::string::npos) << r.err;
  r = Cli({"plot", "t1", "motor", "--db", db_, "--out", out});  // no V_max in Table 1
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("vmax"), std::string::npos) << r.err;
  r = Cli({"plot", "t1", "curves", "--db", db_, "--out", dir_.path() + "/bad.jpg"});
  EXPECT_EQ(r.code, 2);
  r = Cli({"plot", "t1", "surface", "--db", db_, "--out", out});  // no --fit
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir_.path() + "/bad.jpg"));
}

// A small surface fit file of sweep t1, written by hand: 3 x 2 nodes over (m, k), 3 residuals.
void WriteHandWrittenSurfaceFit(const std::string& fit) {
  std::ofstream(fit) << R"({"format": "hopsweep-fit", "version": 1, "fit": "surface", "sweep_id": "t1",
    "database": "x.db", "solver": "spqr", "against": "prefactor_free", "cells": 3, "coefficients": [],
    "dropped_terms": ["L: constant"],
    "surface": {"axes": [{"name": "m", "nodes": [5, 20, 30]}, {"name": "k", "nodes": [4000, 20000]}],
                "physics_model": "full", "correction": [1.21, 1.20, 1.23, 1.22, 1.24, 1.23],
                "lambda": 0.01, "lambda_chosen_by": "gcv", "gcv_score": 1e-5, "effective_dof": 4, "loo_rms_relative": 0.007},
    "residuals": [{"model": "full", "m": 5, "k": 4000, "L": 0.5, "h": 0.7, "theta_num_deg": 21.9, "theta_fit_deg": 21.8, "relative": 0.004},
                  {"model": "full", "m": 30, "k": 20000, "L": 0.5, "h": 0.7, "theta_num_deg": 23.1, "theta_fit_deg": 23.2, "relative": -0.004},
                  {"model": "full", "m": 20, "k": 20000, "L": 0.5, "h": 0.7, "theta_num_deg": 20.8, "theta_fit_deg": 20.8, "relative": 0.0}],
    "rms_relative_residual": 0.003, "max_abs_relative_residual": 0.004})";
}

TEST_F(PlotReportTest, SurfaceAndResidualsFromAHandWrittenFitFile) {
  const std::string fit = dir_.path() + "/fit.json";
  WriteHandWrittenSurfaceFit(fit);
  for (const char* kind : {"surface", "residuals"}) {
    const std::string out = dir_.path() + "/" + kind + ".png";
    const Result r = Cli({"plot", "t1", kind, "--db", db_, "--fit", fit, "--out", out});
    ASSERT_EQ(r.code, 0) << kind << ": " << r.err;
    EXPECT_GT(fs::file_size(out), 5000u);  // a drawn page, not an empty one (see plot_test.cc)
  }
  // A fit of another sweep is refused.
  const Result r = Cli({"plot", "f6", "surface", "--db", db_, "--fit", fit, "--out", dir_.path() + "/x.png"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is for sweep t1"), std::string::npos) << r.err;
}

TEST_F(PlotReportTest, ReportHasEveryTableAndEmbeddedPlotsAndItsCsvs) {
  const std::string out = dir_.path() + "/report";
  const Result r = Cli({"report", "t1", "--db", db_, "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = ReadFile(out + "/index.html");
  for (const char* section : {"<h1>Sweep t1</h1>", "<h2>Spec</h2>", "<h2>Per-cell optima</h2>",
                              "Errors of the paper", "<h3>Summary of s (%)</h3>", "<h3>global</h3>",
                              "<h3>powerlaw</h3>", "<h2>Plots</h2>", "<h2>Correction surface</h2>"}) {
    EXPECT_NE(html.find(section), std::string::npos) << section;
  }
  EXPECT_NE(html.find("paper-table1"), std::string::npos);       // the spec text, escaped
  EXPECT_NE(html.find("&quot;slip&quot;"), std::string::npos);
  // curves, optimum and errors for each of the two physics models, plus the surface and residuals.
  EXPECT_GE(Count(html, "src=\"data:image/png;base64,iVBORw0KGgo"), 6u);
  EXPECT_EQ(Count(html, "http://") + Count(html, "https://") + Count(html, "src=\"http"), 0u);
  EXPECT_EQ(Lines(ReadFile(out + "/samples.csv")), 733u); // header + 732 points
  // Every cell's optimum is the planted one, 1.2 x the prefactor-free angle: e_hat is an exact
  // parabola there, which the refinement through three grid points recovers.
  const std::vector<std::map<std::string, std::string>> optima = CsvRows(ReadFile(out + "/optima.csv"));
  ASSERT_EQ(optima.size(), 12u);
  for (const auto& row : optima) {
    const double planted = PlantedOptimumDeg(row);
    EXPECT_NEAR(std::stod(row.at("theta0_opt_deg")), planted, kPrintedTenDigits * planted) << row.at("m");
    EXPECT_NEAR(std::stod(row.at("ehat_min")), 5.0, kPrintedTenDigits * 5.0);
    EXPECT_EQ(row.at("on_edge"), "no");
  }
  // So Eq. (41) is exact for each, and the prefactor-free form is low by 100 (1 - 1/1.2) %.
  const std::vector<std::map<std::string, std::string>> errors = CsvRows(ReadFile(out + "/errors.csv"));
  ASSERT_EQ(errors.size(), 12u);
  for (const auto& row : errors) {
    EXPECT_NEAR(std::stod(row.at("s_eq41")), 0.0, kPlantedS);
    EXPECT_NEAR(std::stod(row.at("s_prefactor_free")), 100.0 * (1.0 - 1.0 / 1.2), kPlantedS);
  }
  // The page shows those numbers to 6 digits, as the dashboard does (client::kTableNumberFormat):
  // the summary's mean of s is 16.6667 % over all cells.
  EXPECT_NE(html.find("<tr><td>all</td><td>12</td><td>16.6667</td>"), std::string::npos);
  EXPECT_GE(Count(html, "<td>16.6667</td>"), 12u);
  EXPECT_FALSE(fs::exists(out + "/.report-plots"));
}

TEST_F(PlotReportTest, ReportOfTheMainJobDrawsAHeatmapPerApexHeightAndMotorOfSeveralCells) {
  // examples/paper.toml: per physics model 8 robots (h = 0.57 m once, 0.7 m seven times) with
  // two motors each; the heatmaps go over m and k, so h and the motor make the panels. At
  // h = 0.57 m each panel has one cell: a value in a table, not a heatmap.
  WriteSweep(db_, "paper", "paper.toml");
  const std::string out = dir_.path() + "/paper-report";
  const Result r = Cli({"report", "paper", "--db", db_, "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = ReadFile(out + "/index.html");
  EXPECT_EQ(html.find("not drawn"), std::string::npos);
  for (const char* model : {"full", "slip"}) {
    const std::string optimum = std::string("theta0,opt over two cell axes with Eq. (41) contours (model ") + model + ")";
    const std::string errors = std::string("relative error s of Eq. (41) (model ") + model + ")";
    EXPECT_EQ(Count(html, "<figcaption>" + optimum + ": "), 2u) << model;
    EXPECT_EQ(Count(html, "<figcaption>" + errors + ": "), 2u) << model;
    for (const char* panel : {"h = 0.7 m, ge = 20 rad/m, vmax = 48 V", "h = 0.7 m, ge = 50 rad/m, unlimited motor"}) {
      EXPECT_NE(html.find("<figcaption>" + optimum + ": " + panel + "</figcaption>"), std::string::npos) << model << ": " << panel;
    }
    for (const std::string& caption : {optimum, errors}) {
      const std::size_t table = html.find(caption + ", panels of one cell:</p>");
      ASSERT_NE(table, std::string::npos) << caption;
      const std::size_t end = html.find("</table>", table);
      for (const char* panel : {"h = 0.57 m, ge = 20 rad/m, vmax = 48 V", "h = 0.57 m, ge = 50 rad/m, unlimited motor"}) {
        const std::size_t row = html.find(std::string("<td>") + panel + "</td><td>m = 10 kg, k = 10000 N/m</td>", table);
        EXPECT_LT(row, end) << caption << ": " << panel;
      }
    }
  }
  // Fig. 3's layout: one curves figure per model and apex height.
  EXPECT_EQ(Count(html, "<figcaption>e_hat vs theta0 per cell, optimum marked (model slip): h = "), 2u);
  EXPECT_EQ(Count(html, "<figcaption>e_hat vs theta0 per cell, optimum marked (model full): h = "), 2u);
  // Each figure downloadable as SVG with its data as CSV, linked under it.
  const std::size_t figures = Count(html, "<figure>");
  EXPECT_GE(figures, 12u);
  EXPECT_EQ(Count(html, "<p class=\"downloads\">"), figures);
  for (std::size_t i = 0; i < figures; ++i) {
    const std::string name = (i < 10 ? "fig0" : "fig") + std::to_string(i);
    const std::string svg = ReadFile(out + "/figures/" + name + ".svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos) << name;
    const std::string csv = ReadFile(out + "/figures/" + name + ".csv");
    EXPECT_TRUE(csv.rfind("series,x,y\n", 0) == 0 || csv.rfind("x,y,z\n", 0) == 0) << name << ": " << csv.substr(0, 40);
    EXPECT_GT(Lines(csv), 2u) << name;
  }
  // The first figure is the first model's curves at h = 0.57 m: one row per drawn point.
  EXPECT_NE(ReadFile(out + "/figures/fig00.csv").find(": marked"), std::string::npos);
}

TEST_F(PlotReportTest, ReportOfAGivenFitFileShowsItsSummaryAndPlots) {
  const std::string fit = dir_.path() + "/fit.json";
  WriteHandWrittenSurfaceFit(fit);
  const std::string out = dir_.path() + "/report-fit";
  const Result r = Cli({"report", "t1", "--db", db_, "--out", out, "--fit", fit});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = ReadFile(out + "/index.html");
  EXPECT_NE(html.find("From " + fit + "."), std::string::npos);
  EXPECT_NE(html.find("<td>surface.lambda</td><td>0.01</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>dropped</td><td>L: constant</td>"), std::string::npos);
  EXPECT_NE(html.find("alt=\"fitted correction surface\""), std::string::npos);
  EXPECT_NE(html.find("alt=\"residuals of the fit\""), std::string::npos);
  EXPECT_FALSE(fs::exists(out + "/surface-fit.json"));  // given, not fitted for the report
}

TEST_F(PlotReportTest, MotorSweepReportShowsTheMotorPlot) {
  const std::string out = dir_.path() + "/report6";
  const Result r = Cli({"report", "f6", "--db", db_, "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = ReadFile(out + "/index.html");
  EXPECT_NE(html.find("alt=\"motor-limited optimum"), std::string::npos);
}

TEST_F(PlotReportTest, SweepWithoutGaitCellsStillGetsAReport) {
  // Its own database: a store keeps the first result of a point, and f6 has the same points.
  const std::string db = dir_.path() + "/nogait.db";
  WriteSweep(db, "none", "paper-fig6.toml", /*gait=*/false);
  const std::string out = dir_.path() + "/empty";
  const Result r = Cli({"report", "none", "--db", db, "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = ReadFile(out + "/index.html");
  EXPECT_NE(html.find("no cell with a gait"), std::string::npos);
  EXPECT_EQ(Lines(ReadFile(out + "/samples.csv")), 203u);  // header + 202 points
}

TEST_F(PlotReportTest, UncreatableDirectoryExitsTwo) {
  const std::string blocker = dir_.path() + "/file";
  std::ofstream(blocker) << "x";
  const Result r = Cli({"report", "t1", "--db", db_, "--out", blocker + "/sub"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cannot create report directory"), std::string::npos) << r.err;
  EXPECT_EQ(Cli({"report", "nope", "--db", db_, "--out", dir_.path() + "/r"}).code, 2);
  EXPECT_FALSE(fs::exists(dir_.path() + "/r"));
}

}  // namespace
}  // namespace hopsweep::client
