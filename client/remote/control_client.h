#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/protocol/messages.h"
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

class ControlClient {
 public:
  ControlClient(const dds::DdsConfig& config, std::chrono::milliseconds timeout);
  ~ControlClient();

  // Throws std::runtime_error when no coordinator answers within the timeout.
  ControlAnswer Request(protocol::ControlCommand command, const std::string& sweep_id,
                        const std::string& argument);

  // The newest progress message for the sweep since the last call, if any.
  std::optional<protocol::Progress> LatestProgress(const std::string& sweep_id);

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
