#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "idl/participant.h"

// The CLI's side of the control topics: sends one request to the coordinator and collects
// its reply chunks; also follows progress messages for `watch`. Every wait is bounded, and a
// coordinator that never answers is a clear error, not a hang.

namespace hopsweep::client {

struct ControlAnswer {
  bool ok = false;
  std::string error;
  std::vector<std::string> bodies;  // JSON, one per chunk, in order
};

struct ProgressUpdate {
  std::string sweep_id;
  std::string name;
  std::string state;
  std::uint64_t total = 0;
  std::uint64_t done = 0;
  std::uint64_t failed = 0;
  std::uint64_t duplicates = 0;
  std::uint32_t quarantined_jobs = 0;
  std::uint32_t workers_alive = 0;
  double samples_per_s = 0;
  double eta_s = 0;
  std::string message;
};

class ControlClient {
 public:
  ControlClient(const dds::DdsConfig& config, std::chrono::milliseconds timeout);
  ~ControlClient();

  // Throws std::runtime_error when no coordinator answers within the timeout.
  ControlAnswer Request(const std::string& command, const std::string& sweep_id,
                        const std::string& argument);

  // The newest progress message for the sweep since the last call, if any.
  std::optional<ProgressUpdate> LatestProgress(const std::string& sweep_id);

 private:
  void WaitForCoordinator();

  std::chrono::milliseconds timeout_;
  std::string client_id_;
  std::unique_ptr<dds::Participant> participant_;
  eprosima::fastdds::dds::DataWriter* request_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* reply_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* progress_reader_ = nullptr;
  int next_request_ = 0;
};

}  // namespace hopsweep::client
