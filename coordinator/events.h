#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <variant>

#include "core/protocol/messages.h"
#include "idl/identity.h"

// What the DDS edge hands to the coordinator's loop. Listeners only decode and enqueue; all
// work happens on the loop thread, which owns the scheduler and the store.

namespace hopsweep::coordinator {

// sender: the writer's identity on a secured domain (unset otherwise), whose name the declared
// worker id must carry (idl/identity.h).
struct WorkRequestEvent {
  protocol::WorkRequest request;
  std::string participant;  // writer's participant, to name the worker when it is lost
  std::optional<dds::PeerIdentity> sender;
};

struct ResultEvent {
  protocol::ResultBatch batch;
  std::string participant;
  std::optional<dds::PeerIdentity> sender;
};

struct ParticipantLostEvent {
  std::string participant;
};

struct ControlEvent {
  protocol::ControlRequest request;
  std::string unknown_command;  // set: the request named no command this build knows
  std::string participant;
  // Who sent it: the subject and role its permissions allow it to write as (a sweep's owner).
  // Unset on an unsecured domain; on a secured one the edge passes only client, admin and
  // viewer senders (a viewer's only with a read-only command).
  std::optional<dds::PeerIdentity> sender;
};

// A call from another thread of this process (the embedded `hopsweep run`), run on the loop.
struct CallEvent {
  std::function<void()> call;
};

using Event = std::variant<WorkRequestEvent, ResultEvent, ParticipantLostEvent, ControlEvent,
                           CallEvent>;

class EventQueue {
 public:
  void Push(Event event) {
    {
      std::lock_guard lock(mutex_);
      events_.push_back(std::move(event));
    }
    ready_.notify_one();
  }

  std::optional<Event> Pop(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!ready_.wait_for(lock, timeout, [&] { return !events_.empty(); })) return std::nullopt;
    Event event = std::move(events_.front());
    events_.pop_front();
    return event;
  }

  std::size_t Size() {
    std::lock_guard lock(mutex_);
    return events_.size();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Event> events_;
};

}  // namespace hopsweep::coordinator
