#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "client/analysis/fit_file.h"
#include "client/cli/cli.h"
#include "tests/client/cli_run.h"
#include "tests/scratch_dir.h"

// `hopsweep predict` end to end through the CLI, on fit files written by the analysis library.

namespace hopsweep::client {
namespace {

// The CLI prints JSON doubles exactly; the only difference to the library's value is round-off.
constexpr double kRoundOff = 1e-12;

using hopsweep::testing::CliRun;
using hopsweep::testing::Hopsweep;

std::string WriteSurface(const std::string& dir) {
  analysis::FitFile f;
  f.fit = analysis::FitModel::kSurface;
  f.sweep_id = "synthetic";
  f.dropped_terms = {"L: constant 0.5 in the data"};
  analysis::CorrectionSurface s;
  s.axes = {{"m", 0, {5, 30}}, {"k", 1, {4000, 20000}}, {"h", 3, {0.6, 0.8}}};
  s.correction = {1.1, 1.2, 1.15, 1.25, 1.3, 1.35, 1.2, 1.4};
  f.surface = analysis::FitFileSurface{s, "full", 0.1, "given", 0, 0, 0};
  const std::string path = dir + "/surface.json";
  analysis::WriteFitFile(path, f);
  return path;
}

TEST(Predict, SurfaceJsonHasTheFactorAndTheFormula) {
  testing::ScratchDir dir;
  const std::string path = WriteSurface(dir.path());
  const CliRun run = Hopsweep({"predict", "--fit", path.c_str(), "--m", "10", "--k", "9000", "--h", "0.7", "--json"});
  ASSERT_EQ(run.code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  const double an = std::pow(10 * 9.81 * 0.2 / (9000 * 0.25), 0.25) * 180 / 3.14159265358979323846;
  EXPECT_NEAR(json["theta_an_deg"].get<double>(), an, kRoundOff * an);
  const analysis::FitFile f = analysis::ReadFitFile(path);
  EXPECT_NEAR(json["factor"].get<double>(), analysis::Evaluate(f.surface->surface, {10, 9000, 0.5, 0.7}), kRoundOff);
  EXPECT_NEAR(json["theta0_deg"].get<double>(), json["factor"].get<double>() * an, kRoundOff * an);
  EXPECT_EQ(json["L"], 0.5);  // the robot default
}

TEST(Predict, TextNamesTheFitAndTheFactor) {
  testing::ScratchDir dir;
  const std::string path = WriteSurface(dir.path());
  const CliRun run = Hopsweep({"predict", "--fit", path.c_str(), "--h", "0.7"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("factor applied"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("L: constant 0.5"), std::string::npos) << run.out;
}

TEST(Predict, OutsideTheSurfaceIsExitTwoNamingFieldValueAndRange) {
  testing::ScratchDir dir;
  const std::string path = WriteSurface(dir.path());
  const CliRun run = Hopsweep({"predict", "--fit", path.c_str(), "--m", "40", "--h", "0.7"});
  EXPECT_EQ(run.code, 2);
  EXPECT_TRUE(run.out.empty());
  EXPECT_NE(run.err.find("m"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("40"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("[5, 30]"), std::string::npos) << run.err;
}

TEST(Predict, AWrongFileIsExitTwo) {
  testing::ScratchDir dir;
  const std::string path = dir.path() + "/x.json";
  std::ofstream(path) << R"({"format": "hopsweep-sweep"})";
  const CliRun run = Hopsweep({"predict", "--fit", path.c_str(), "--h", "0.7"});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("not a hopsweep fit file"), std::string::npos) << run.err;
  const CliRun missing = Hopsweep({"predict", "--fit", "/nonexistent/fit.json", "--h", "0.7"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("cannot read"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace hopsweep::client
