#include "worker/job_runner.h"

#include <chrono>

#include "worker/model/sample.h"
#include "worker/model/sample_fields.h"
#include "worker/model/validation_error.h"
#include "worker/model/warm_start.h"

namespace hopsweep::worker {

void RunJob(const spec::SweepSpec& spec, std::uint64_t begin, std::uint64_t end,
            std::span<const std::uint32_t> offsets, model::Workspace& workspace,
            const BatchSink& sink, const std::function<bool()>& cancelled) {
  std::vector<std::uint32_t> all;
  if (offsets.empty()) {
    for (std::uint64_t i = 0; i < end - begin; ++i) all.push_back(static_cast<std::uint32_t>(i));
    offsets = all;
  }
  std::vector<coordinator::ResultSample> batch;
  model::WarmStart warm;
  std::uint64_t cell = UINT64_MAX;
  const auto fields = model::SampleFields();
  for (std::size_t n = 0; n < offsets.size(); ++n) {
    if (cancelled && cancelled()) break;
    const std::uint64_t idx = begin + offsets[n];
    const spec::Point point = spec::PointAt(spec, idx);
    if (point.cell != cell) {
      warm = model::WarmStart();  // a new theta0 line
      cell = point.cell;
    }
    coordinator::ResultSample record;
    record.offset = offsets[n];
    const auto start = std::chrono::steady_clock::now();
    model::Sample sample;
    try {
      model::Validate(point.params, point.gait);
      sample = model::ComputeSample(point.params, point.gait, workspace,
                                    warm.Guess(point.gait.touchdown_angle_rad));
    } catch (const std::exception& e) {
      // The spec was validated before dispatch; a point that still fails is reported, not fatal.
      sample.status = model::SampleStatus::kIntegratorFailed;
      sample.message = e.what();
    }
    record.wall_time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    if (model::HasGait(sample)) warm.Remember(point.gait.touchdown_angle_rad, sample.apex_speed_m_per_s);
    record.status = std::string(model::Name(sample.status));
    record.message = sample.message;
    record.values.reserve(fields.size());
    for (const model::SampleField& f : fields) record.values.push_back(f.get(sample));
    batch.push_back(std::move(record));
    const bool last = n + 1 == offsets.size();
    if (batch.size() >= kBatchSamples || last) {
      sink(std::move(batch), last);
      batch.clear();
    }
  }
}

}  // namespace hopsweep::worker
