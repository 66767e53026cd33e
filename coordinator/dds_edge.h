#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_set>
#include <vector>

#include "coordinator/buffer_pool.h"
#include "coordinator/events.h"
#include "coordinator/job_transport.h"
#include "idl/participant.h"

// The coordinator's DDS edge: subscribes to work requests, results and control requests,
// watches participant discovery for lost workers, and publishes assignments, control replies
// and progress. Listeners decode (idl/wire.h), count what they cannot, and enqueue; nothing else.
// On a secured domain (an identity in the config) they first check the sender's role, read from
// the writer's permission-checked partition (dds::Participant::SenderOf): work requests and
// results only from workers, control requests only from clients, admins and viewers (viewers:
// list, status and query only), and a worker's messages only under a worker id of its own
// identity (idl/identity.h). A refused message never reaches the loop; it is counted, and a
// refused control request is answered with an error.

namespace hopsweep::coordinator {

// Messages refused for their sender's role (secured domains only), and remote participants
// whose authentication failed.
struct RoleRefusals {
  std::uint64_t work_requests = 0;  // not from a worker
  std::uint64_t results = 0;        // not from a worker
  std::uint64_t controls = 0;       // not from a client, admin or viewer; a viewer's non-read-only
  std::uint64_t foreign_worker_ids = 0;  // requests and results naming a worker id not the sender's
  std::uint64_t unauthenticated_participants = 0;
};

class DdsEdge final : public JobTransport {
 public:
  // `check_sender_roles` false skips the role checks below (a test's counterpart only).
  DdsEdge(const dds::DdsConfig& config, EventQueue& queue, bool check_sender_roles = true);
  ~DdsEdge() override;

  void Assign(const protocol::Assignment& assignment) override;
  void Reply(const protocol::ControlReply& reply);
  void PublishProgress(const protocol::Progress& progress);

  // A result batch's sample buffer, handed back by the loop once the batch is stored: the
  // results listener deserializes the next batch into it (buffer_pool.h).
  void GiveBack(std::vector<std::uint8_t>&& buffer) { buffers_.GiveBack(std::move(buffer)); }

  std::uint64_t wrong_version() const { return wrong_version_; }
  std::uint64_t malformed() const { return malformed_; }
  RoleRefusals refusals() const;

 private:
  class Listeners;
  void Deliver(WorkRequestEvent&& event);
  void Deliver(ResultEvent&& event);
  void Deliver(ControlEvent&& event);

  // True the first time this (sender, client, request id) is refused.
  bool FirstRefusal(const ControlEvent& event);

  EventQueue& queue_;
  const bool check_roles_;
  // Enough for the batches between the listener and the loop; a typical batch is ~200 kB.
  BufferPool buffers_{16, 4u << 20};
  std::atomic<std::uint64_t> wrong_version_{0};
  std::atomic<std::uint64_t> malformed_{0};
  std::atomic<std::uint64_t> refused_work_requests_{0};
  std::atomic<std::uint64_t> refused_results_{0};
  std::atomic<std::uint64_t> refused_controls_{0};  // once per refused request, not per resend
  std::atomic<std::uint64_t> refused_worker_ids_{0};
  std::mutex refused_mutex_;
  std::deque<std::string> refused_order_;  // the remembered refusals, oldest first
  std::unordered_set<std::string> refused_seen_;
  std::unique_ptr<Listeners> listeners_;
  std::unique_ptr<dds::Participant> participant_;
  eprosima::fastdds::dds::DataWriter* assignment_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* reply_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* progress_writer_ = nullptr;
};

}  // namespace hopsweep::coordinator
