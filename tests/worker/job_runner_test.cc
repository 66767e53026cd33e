#include "worker/job_runner.h"

#include <gtest/gtest.h>

#include "coordinator/spec/job_plan.h"
#include "tests/test_tolerances.h"
#include "worker/model/sample.h"
#include "worker/model/sample_fields.h"

namespace hopsweep::worker {
namespace {

spec::SweepSpec Fig3() {
  return spec::LoadSpecFile(std::string(HOPSWEEP_SOURCE_DIR) + "/examples/paper-fig3.toml", {});
}

struct Collected {
  std::vector<coordinator::ResultSample> samples;
  std::vector<std::size_t> batch_sizes;
  int last_flags = 0;
};

Collected RunAll(const spec::SweepSpec& spec, std::uint64_t begin, std::uint64_t end,
              std::vector<std::uint32_t> offsets = {}) {
  Collected c;
  model::Workspace workspace;
  RunJob(spec, begin, end, offsets, workspace, [&](std::vector<coordinator::ResultSample>&& batch, bool last) {
    c.batch_sizes.push_back(batch.size());
    c.last_flags += last ? 1 : 0;
    for (auto& s : batch) c.samples.push_back(std::move(s));
  });
  return c;
}

TEST(JobRunner, ComputesEveryPointInOrderWithOneFinalBatch) {
  const spec::SweepSpec spec = Fig3();
  const spec::JobRange job = spec::JobAt(spec, 0);
  const Collected c = RunAll(spec, job.begin, job.end);
  ASSERT_EQ(c.samples.size(), job.end - job.begin);
  EXPECT_EQ(c.last_flags, 1);
  for (std::size_t size : c.batch_sizes) EXPECT_LE(size, kBatchSamples);
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    EXPECT_EQ(c.samples[i].offset, i);
    EXPECT_EQ(c.samples[i].status, "ok");
    EXPECT_EQ(c.samples[i].values.size(), model::SampleFields().size());
    EXPECT_GT(c.samples[i].wall_time_us, 0.0);
  }
}

// Each value must be the one a cold, standalone sample gives: warm starts change how the gait
// root is reached, not where it is (both stop at |theta(t_mid)| <= 1e-12 rad).
TEST(JobRunner, WarmStartedValuesEqualColdSamples) {
  const spec::SweepSpec spec = Fig3();
  const Collected c = RunAll(spec, 40, 60);  // crosses from one theta0 line into the next at 51
  model::Workspace workspace;
  const std::size_t ehat = model::SampleFieldIndex("ehat");
  for (const auto& s : c.samples) {
    const spec::Point p = spec::PointAt(spec, 40 + s.offset);
    const model::Sample cold = model::ComputeSample(p.params, p.gait, workspace);
    // 1e-9 relative: the two gait roots agree to ~1e-11 m/s in x_dot0 (see gait_solver_test).
    EXPECT_NEAR(s.values[ehat], cold.energy_per_metre_J_per_m, 1e-9 * cold.energy_per_metre_J_per_m)
        << "idx " << 40 + s.offset;
  }
}

TEST(JobRunner, ComputesOnlyTheRequestedOffsets) {
  const spec::SweepSpec spec = Fig3();
  const Collected c = RunAll(spec, 0, 51, {3, 10, 50});
  ASSERT_EQ(c.samples.size(), 3u);
  EXPECT_EQ(c.samples[0].offset, 3u);
  EXPECT_EQ(c.samples[2].offset, 50u);
  EXPECT_EQ(c.last_flags, 1);
}

TEST(JobRunner, AFailingPointIsAStatusNotAnException) {
  const spec::SweepSpec spec = spec::ParseSpec(
      "name = \"soft\"\nmodel = \"slip\"\n[robot]\nk = 500.0\nh = 0.6\ntheta0 = [20.0, 45.0]\n", "t", {});
  const Collected c = RunAll(spec, 0, 2);
  ASSERT_EQ(c.samples.size(), 2u);
  EXPECT_EQ(c.samples[1].status, "falls");
  EXPECT_FALSE(c.samples[1].message.empty());
}

}  // namespace
}  // namespace hopsweep::worker
