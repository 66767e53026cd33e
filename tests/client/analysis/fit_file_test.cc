#include "client/analysis/fit_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tests/scratch_dir.h"
#include "core/model/validation_error.h"

namespace hopsweep::analysis {
namespace {

// JSON numbers are written with 17 significant digits (nlohmann round-trips doubles exactly),
// so a prediction from a re-read file equals the in-memory one to round-off of the evaluation.
constexpr double kRoundTrip = 1e-14;

FitFile SurfaceFile() {
  std::vector<SurfacePoint> points;
  for (double m : {5.0, 12.0, 20.0, 30.0}) {
    for (double k : {4000.0, 10000.0, 20000.0}) {
      for (double h : {0.6, 0.7}) {
        const double an = std::pow(m * 9.81 * (h - 0.5) / (k * 0.25), 0.25);
        points.push_back({{m, k, 0.5, h}, an * (1.2 + 0.01 * std::sin(m) + 0.1 * (h - 0.6)), an});
      }
    }
  }
  auto solver = LeastSquaresSolver::Create(LeastSquaresSolver::Kind::kSuiteSparseQR);
  const SurfaceFit fit = FitCorrectionSurface(points, *solver);
  FitFile f;
  f.fit = FitModel::kSurface;
  f.sweep_id = "synthetic";
  f.database = "none.db";
  f.cells = fit.observations;
  f.dropped_terms = fit.dropped;
  f.surface = FitFileSurface{fit.surface, "full", fit.lambda, "gcv", fit.gcv_score, fit.effective_dof, fit.loo_rms_relative};
  f.rms_relative_residual = fit.rms_relative_residual;
  f.max_abs_relative_residual = fit.max_abs_relative_residual;
  return f;
}

TEST(FitFile, SurfaceRoundTripPredictsTheSame) {
  testing::ScratchDir dir;
  const FitFile f = SurfaceFile();
  const std::string path = dir.path() + "/fit.json";
  WriteFitFile(path, f);
  const FitFile back = ReadFitFile(path);
  ASSERT_TRUE(back.surface);
  EXPECT_EQ(back.surface->surface.correction.size(), f.surface->surface.correction.size());
  EXPECT_EQ(back.dropped_terms, f.dropped_terms);
  const PredictInput in{17.0, 13000.0, 0.5, 0.65, 9.81};
  const Prediction a = Predict(f, in), b = Predict(back, in);
  EXPECT_NEAR(a.theta0_deg, b.theta0_deg, kRoundTrip * a.theta0_deg);
  // The factor applied is the surface's value there, and theta0 = factor * theta_an.
  EXPECT_NEAR(b.factor, Evaluate(f.surface->surface, {17.0, 13000.0, 0.5, 0.65}), kRoundTrip);
  EXPECT_NEAR(b.theta0_deg, b.factor * b.theta_an_deg, kRoundTrip * b.theta0_deg);
}

TEST(FitFile, GlobalAndPowerLawPredict) {
  FitFile g;
  g.fit = FitModel::kGlobal;
  g.coefficients = {{"c", 1.2, 0.002}};
  const PredictInput in{10.0, 10000.0, 0.5, 0.57, 9.81};
  const Prediction p = Predict(FitFileFromJson(nlohmann::json::parse(ToJson(g).dump()), "mem"), in);
  const double an = std::pow(10.0 * 9.81 * 0.07 / (10000.0 * 0.25), 0.25) * 180.0 / 3.14159265358979323846;
  EXPECT_NEAR(p.theta_an_deg, an, kRoundTrip * an);
  EXPECT_NEAR(p.theta0_deg, 1.2 * an, kRoundTrip * an);
  FitFile w;
  w.fit = FitModel::kPowerLaw;  // theta = C m^a k^b h_d^c: with the 1/4 exponents and C = 1.2 (g/L^2)^(1/4)
  w.coefficients = {{"log_C", std::log(1.2 * std::pow(9.81 / 0.25, 0.25)), 0}, {"alpha_m", 0.25, 0},
                    {"beta_k", -0.25, 0}, {"gamma_h_d", 0.25, 0}};
  EXPECT_NEAR(Predict(w, in).factor, 1.2, kRoundTrip);
}

TEST(FitFile, OutsideTheSurfaceIsAValidationErrorNamingTheField) {
  const FitFile f = SurfaceFile();
  try {
    Predict(f, {10.0, 25000.0, 0.5, 0.65, 9.81});
    FAIL() << "predicted outside the surface";
  } catch (const model::ValidationError& e) {
    EXPECT_EQ(e.field(), "k");
    EXPECT_NE(std::string(e.what()).find("25000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[4000, 20000]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Predict(f, {10.0, 10000.0, 0.5, 0.45, 9.81}), model::ValidationError);  // h <= L
  try {
    Predict(f, {10.0, 10000.0, 0.5, 0.5, 9.81});  // h = L: h_d = 0, no prefactor-free angle
    FAIL() << "predicted at h = L";
  } catch (const model::ValidationError& e) {
    EXPECT_EQ(e.field(), "h");
  }
}

TEST(FitFile, MalformedFilesAreClearErrors) {
  testing::ScratchDir dir;
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    const std::string path = dir.path() + "/bad.json";
    std::ofstream(path) << text;
    try {
      ReadFitFile(path);
      ADD_FAILURE() << "read " << text;
    } catch (const FitFileError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("{not json", "not valid JSON");
  expect_error(R"({"format": "something-else"})", "not a hopsweep fit file");
  nlohmann::json j = ToJson(SurfaceFile());
  j["version"] = 2;
  expect_error(j.dump(), "version 2");
  j = ToJson(SurfaceFile());
  j["surface"]["correction"].erase(0);
  expect_error(j.dump(), "correction factors for");
  j = ToJson(SurfaceFile());
  j.erase("residuals");
  expect_error(j.dump(), "missing key \"residuals\"");
  j = ToJson(SurfaceFile());
  j["residuals"] = nlohmann::json::parse(R"([{"model": "walker", "m": 5, "k": 4000, "L": 0.5, "h": 0.7,
                                             "theta_num_deg": 21.9, "theta_fit_deg": 21.8, "relative": 0.004}])");
  expect_error(j.dump(), "unknown model \"walker\" (slip|full)");
  EXPECT_THROW(ReadFitFile(dir.path() + "/absent.json"), FitFileError);
}

}  // namespace
}  // namespace hopsweep::analysis
