#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "coordinator/job_transport.h"
#include "coordinator/spec/sweep_spec.h"
#include "worker/model/workspace.h"

// Computes one job: the points [begin, end) of a sweep (or the listed offsets of it), in grid
// order, each gait solve warm-started from the previous points of the same theta0 line.
// Results are handed out in batches; a sample that fails is a status in its record, never an
// exception.

namespace hopsweep::worker {

// Results per message: ~128 samples x ~30 numbers is ~35 kB, one UDP-fragmented message.
inline constexpr std::size_t kBatchSamples = 128;

using BatchSink = std::function<void(std::vector<coordinator::ResultSample>&& samples, bool last)>;

void RunJob(const spec::SweepSpec& spec, std::uint64_t begin, std::uint64_t end,
            std::span<const std::uint32_t> offsets, model::Workspace& workspace,
            const BatchSink& sink, const std::function<bool()>& cancelled = {});

}  // namespace hopsweep::worker
