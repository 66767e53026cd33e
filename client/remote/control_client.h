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
// coordinator that never answers is a clear error, not a hang. Client and request ids are random
// 128-bit values (no one can send a request under ours ahead of us), and a reply counts only when
// it carries the request id we sent and comes from the coordinator this client is bound to: the
// first participant that answers, and on a secured domain only one whose certificate's role is
// coordinator.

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
  bool FromBoundCoordinator(const eprosima::fastdds::dds::SampleInfo& info);

  std::chrono::milliseconds timeout_;
  std::string client_id_;
  std::unique_ptr<dds::Participant> participant_;
  eprosima::fastdds::dds::DataWriter* request_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* reply_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* progress_reader_ = nullptr;
  std::optional<eprosima::fastrtps::rtps::GuidPrefix_t> coordinator_;  // bound at the first reply
};

}  // namespace hopsweep::client
