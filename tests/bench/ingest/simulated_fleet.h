#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/protocol/messages.h"
#include "idl/participant.h"

// Simulated workers for the capacity benchmark: `workers` logical workers spread over a few DDS
// participants, speaking hopsweep's protocol to a real coordinator. Each answers an assignment
// at once with a result batch of real samples (a pool computed beforehand, replayed), then asks
// for more, so the coordinator is fed as fast as it takes work. Also submits the sweep and
// follows its progress.

namespace hopsweep::bench {

struct FleetOptions {
  int workers = 200;
  int participants = 4;
  dds::DdsConfig dds;
  std::uint32_t credits = 2;  // jobs each logical worker may hold, like a one-thread worker
};

struct FleetCounts {
  std::uint64_t assignments = 0;
  std::uint64_t batches = 0;
  std::uint64_t samples = 0;
  std::uint64_t wire_bytes = 0;  // serialized result batches, as DDS sends them
};

class SimulatedFleet {
 public:
  SimulatedFleet(FleetOptions options, std::vector<protocol::ResultSample> pool);
  ~SimulatedFleet();
  SimulatedFleet(const SimulatedFleet&) = delete;
  SimulatedFleet& operator=(const SimulatedFleet&) = delete;

  // Submits a spec and returns the coordinator's sweep id; throws when refused or unanswered.
  std::string Submit(const std::string& spec_text, double timeout_s);
  // The newest progress of the sweep (blocks up to timeout_s for one).
  std::optional<protocol::Progress> WaitProgress(const std::string& sweep_id, double timeout_s);
  FleetCounts counts() const;

 private:
  struct Shard;
  void Serve(Shard& shard);

  FleetOptions options_;
  std::vector<protocol::ResultSample> pool_;
  std::vector<std::unique_ptr<Shard>> shards_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> assignments_{0}, batches_{0}, samples_{0}, wire_bytes_{0};
};

}  // namespace hopsweep::bench
