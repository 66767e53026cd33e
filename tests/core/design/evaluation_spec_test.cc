#include "core/design/evaluation_spec.h"

#include <gtest/gtest.h>

#include <cmath>

#include <string>

namespace hopsweep::design {
namespace {

std::string Example(const std::string& name) { return std::string(HOPSWEEP_SOURCE_DIR) + "/examples/" + name; }

TEST(EvaluationSpec, IsAnAdaptiveSweepOfExactlyTheDesign) {
  const DesignSpec d = LoadDesignFile(Example("redesign-fig3.toml"));
  const double ge = 548.5991045325744;  // not short in decimal: the text must carry all 17 digits
  const std::string text = EvaluationSpecText(d, {ge});
  EXPECT_EQ(text.find("[design"), std::string::npos) << text;
  const spec::SweepSpec sweep = spec::ParseSpec(text, "e.toml", {});
  ASSERT_TRUE(sweep.optimize.has_value());
  EXPECT_EQ(sweep.total_points, d.base.total_points);
  const spec::Point p = spec::PointAt(sweep, 0);
  EXPECT_EQ(p.params.motor.transmission_rad_per_m, ge);
  EXPECT_EQ(p.params.motor.max_voltage_V, 48.0);
  EXPECT_EQ(p.params.robot.stiffness_N_per_m, 10000.0);
  EXPECT_EQ(p.gait.apex_height_m, 0.57);
}

TEST(EvaluationSpec, DependsOnTheRobotAndTheValuesOnly) {
  const DesignSpec d = LoadDesignFile(Example("redesign-fig3.toml"));
  DesignSpec wider = d;
  wider.variables[0].to = 4000.0;
  wider.search.scan = 17;
  EXPECT_EQ(EvaluationSpecText(d, {123.0}), EvaluationSpecText(wider, {123.0}));
  EXPECT_NE(EvaluationSpecText(d, {123.0}), EvaluationSpecText(d, {std::nextafter(123.0, 200.0)}));
}

TEST(EvaluationSpec, SetsARobotParameter) {
  DesignSpec d = LoadDesignFile(Example("redesign-fig3.toml"));
  DesignVariable k;
  k.name = "k";
  k.field = model::FindParamField("k");
  k.from = 5000.0;
  k.to = 20000.0;
  d.variables.push_back(k);
  const spec::Point p = spec::PointAt(spec::ParseSpec(EvaluationSpecText(d, {100.0, 12345.678}), "e.toml", {}), 0);
  EXPECT_EQ(p.params.robot.stiffness_N_per_m, 12345.678);
  EXPECT_EQ(p.params.motor.transmission_rad_per_m, 100.0);
}

}  // namespace
}  // namespace hopsweep::design
