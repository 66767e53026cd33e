#include "client/serve/live_progress.h"

#include <atomic>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <mutex>

#include "client/remote/control_client.h"
#include "client/serve/background_loop.h"
#include "idl/hopsweepPubSubTypes.h"
#include "idl/participant.h"
#include "idl/topics.h"
#include "idl/wire.h"

namespace hopsweep::serve {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// Decodes progress messages and hands them to the board; nothing else on the DDS thread.
class ProgressListener : public fdds::DataReaderListener {
 public:
  explicit ProgressListener(LiveBoard& board) : board_(board) {}

  void on_data_available(fdds::DataReader* reader) override {
    msg::Progress m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      protocol::Progress p;
      if (!info.valid_data || wire::Decode(m, p) != wire::Decoded::kOk) continue;
      board_.Publish({std::move(p), ProgressSource::kLive, UnixNow()});
    }
  }

 private:
  LiveBoard& board_;
};

// How often the workers' status is asked for while someone looks, and for how long after.
constexpr double kStatusPeriodS = 2.0;
constexpr double kStatusInterestS = 30.0;

WorkersView ParseStatus(const client::ControlAnswer& answer) {
  WorkersView view;
  view.fetched_at_s = UnixNow();
  if (!answer.ok || answer.bodies.empty()) {
    view.reason = answer.ok ? "empty status reply" : answer.error;
    return view;
  }
  try {
    const auto status = protocol::ParseBody<protocol::StatusReply>(answer.bodies[0]);
    view.available = true;
    view.workers_alive = status.workers_alive;
    view.workers = status.workers;
    view.ignored_messages = status.ignored_messages;
  } catch (const nlohmann::json::exception& e) {
    view.reason = std::string("this coordinator's status reply is not one this build reads: ") + e.what();
  }
  return view;
}

}  // namespace

struct LiveLink::Impl {
  Impl(const LiveConfig& config, LiveBoard& board)
      : dds_config(dds::ResolveConfig({config.dds_profile, config.domain, "hopsweep_participant", config.identity})),
        timeout(static_cast<int>(config.timeout_s * 1000)),
        listener(board),
        participant(std::make_unique<dds::Participant>(dds_config, "hopsweep serve")) {
    progress_reader = participant->CreateReader(
        participant->TopicFor(dds::kProgressTopic, new msg::ProgressPubSubType()), &listener);
    status_loop = std::make_unique<BackgroundLoop>(std::chrono::duration<double>(kStatusPeriodS), [this] {
      RefreshStatus();
      return false;
    });
  }

  ~Impl() {
    status_loop->Stop();
    participant->Close();  // before the listener it calls goes
  }

  // One ControlClient, made on first use (its participant discovers the coordinator once).
  client::ControlAnswer Ask(protocol::ControlCommand command, const std::string& id, const std::string& argument) {
    std::lock_guard lock(control_mutex);
    try {
      if (!control) control = std::make_unique<client::ControlClient>(dds_config, timeout);
      return control->Request(command, id, argument);
    } catch (const std::exception& e) {
      client::ControlAnswer failed;
      failed.error = e.what();
      return failed;
    }
  }

  // Asks while someone looked within kStatusInterestS.
  void RefreshStatus() {
    {
      std::lock_guard lock(status_mutex);
      if (UnixNow() - status_asked_at >= kStatusInterestS) return;
    }
    WorkersView view = ParseStatus(Ask(protocol::ControlCommand::kStatus, "", ""));
    std::lock_guard lock(status_mutex);
    status = std::move(view);
  }

  dds::DdsConfig dds_config;
  std::chrono::milliseconds timeout;
  ProgressListener listener;
  std::unique_ptr<dds::Participant> participant;
  fdds::DataReader* progress_reader = nullptr;

  std::mutex control_mutex;
  std::unique_ptr<client::ControlClient> control;

  std::mutex status_mutex;
  double status_asked_at = 0;
  WorkersView status{false, "asking the coordinator", {}, std::nullopt, std::nullopt, 0};
  std::unique_ptr<BackgroundLoop> status_loop;  // made last, stopped first
};

LiveLink::LiveLink(const LiveConfig& config, LiveBoard& board) : impl_(std::make_unique<Impl>(config, board)) {}
LiveLink::~LiveLink() = default;

int LiveLink::domain_id() const { return impl_->participant->domain_id(); }

ControlOutcome LiveLink::Submit(const std::string& origin, const std::string& spec_text) {
  const client::ControlAnswer answer = impl_->Ask(protocol::ControlCommand::kSubmit, origin, spec_text);
  ControlOutcome out{answer.ok, answer.error, {}};
  if (!out.ok) return out;
  try {
    out.submitted = protocol::ParseBody<protocol::SubmitReply>(answer.bodies.at(0));
  } catch (const std::exception& e) {  // a missing chunk or a body this build cannot read
    out = {false, std::string("the coordinator's submit reply is not one this build reads: ") + e.what(), {}};
  }
  return out;
}

ControlOutcome LiveLink::Cancel(const std::string& sweep_id) {
  const client::ControlAnswer answer = impl_->Ask(protocol::ControlCommand::kCancel, sweep_id, "");
  return {answer.ok, answer.error, {}};
}

WorkersView LiveLink::Workers() {
  bool first = false;
  WorkersView view;
  {
    std::lock_guard lock(impl_->status_mutex);
    first = UnixNow() - impl_->status_asked_at >= kStatusInterestS;
    impl_->status_asked_at = UnixNow();
    view = impl_->status;
  }
  if (first) impl_->status_loop->Wake();  // someone asked after a quiet spell: refresh now, not at its next period
  return view;
}

}  // namespace hopsweep::serve
