#include "tests/bench/ingest/simulated_fleet.h"

#include <chrono>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <map>
#include <stdexcept>

#include "idl/hopsweepPubSubTypes.h"
#include "idl/topics.h"
#include "core/spec/point_cursor.h"
#include "idl/wire.h"

namespace hopsweep::bench {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

constexpr double kHeartbeatS = 0.2;  // as a real worker asks when idle

}  // namespace

// One participant and the logical workers it carries.
struct SimulatedFleet::Shard : fdds::DataReaderListener {
  explicit Shard(int index) : index(index) {}
  int index;
  std::unique_ptr<dds::Participant> participant;
  fdds::DataWriter* requests = nullptr;
  fdds::DataWriter* results = nullptr;
  fdds::DataWriter* controls = nullptr;
  fdds::DataReader* replies = nullptr;
  fdds::DataReader* progress = nullptr;
  struct Logical {
    std::uint32_t held = 0;       // jobs it holds
    std::uint64_t received = 0;   // assignments it has received
  };
  std::map<std::string, Logical> workers;
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<protocol::Assignment> inbox;
  std::thread thread;

  void on_data_available(fdds::DataReader* reader) override {
    msg::JobAssignment m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      protocol::Assignment a;
      if (!info.valid_data || wire::Decode(m, a) != wire::Decoded::kOk) continue;
      std::lock_guard lock(mutex);
      auto it = workers.find(a.worker_id);
      if (it == workers.end()) continue;  // another shard's worker
      ++it->second.held;
      ++it->second.received;
      inbox.push_back(std::move(a));
      ready.notify_one();
    }
  }
};

SimulatedFleet::SimulatedFleet(FleetOptions options, protocol::SampleColumns pool)
    : options_(std::move(options)), pool_(std::move(pool)) {
  // Several participants in one process: Fast DDS 2.9 delivers between them in-process, and its
  // built-in discovery endpoints then deadlock (PDP against EDP mutexes, seen here with four
  // participants). Real workers are one participant per process, so this changes nothing they do.
  eprosima::fastrtps::LibrarySettingsAttributes library;
  library.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(library);
  for (int s = 0; s < options_.participants; ++s) {
    auto shard = std::make_unique<Shard>(s);
    shard->participant = std::make_unique<dds::Participant>(options_.dds, "ingest-bench-" + std::to_string(s));
    dds::Participant& p = *shard->participant;
    shard->requests = p.CreateWriter(p.TopicFor(dds::kWorkRequestTopic, new msg::WorkRequestPubSubType()));
    shard->results = p.CreateWriter(p.TopicFor(dds::kResultTopic, new msg::ResultBatchPubSubType()));
    p.CreateReader(p.TopicFor(dds::kAssignmentTopic, new msg::JobAssignmentPubSubType()), shard.get());
    if (s == 0) {
      shard->controls = p.CreateWriter(p.TopicFor(dds::kControlRequestTopic, new msg::ControlRequestPubSubType()));
      shard->replies = p.CreateReader(p.TopicFor(dds::kControlReplyTopic, new msg::ControlReplyPubSubType()));
      shard->progress = p.CreateReader(p.TopicFor(dds::kProgressTopic, new msg::ProgressPubSubType()));
    }
    for (int w = s; w < options_.workers; w += options_.participants) {
      shard->workers["sim-" + std::to_string(w)] = {};
    }
    shards_.push_back(std::move(shard));
  }
  for (auto& shard : shards_) shard->thread = std::thread([this, s = shard.get()] { Serve(*s); });
}

SimulatedFleet::~SimulatedFleet() {
  stop_ = true;
  for (auto& shard : shards_) {
    shard->ready.notify_all();
    if (shard->thread.joinable()) shard->thread.join();
  }
  for (auto& shard : shards_) shard->participant.reset();
}

void SimulatedFleet::Serve(Shard& shard) {
  msg::ResultBatchPubSubType type;
  msg::ResultBatch message;
  auto ask = [&](const std::string& id, Shard::Logical w) {
    protocol::WorkRequest r{{id, "sim-host", "ingest-bench", 1},
                            w.held < options_.credits ? options_.credits - w.held : 0, w.received, {}, {}, {}};
    msg::WorkRequest m;
    wire::Encode(r, m);
    shard.requests->write(&m);
  };
  auto next_heartbeat = Clock::now();
  while (!stop_) {
    if (Clock::now() >= next_heartbeat) {
      std::vector<std::pair<std::string, Shard::Logical>> all;
      {
        std::lock_guard lock(shard.mutex);
        for (const auto& [id, w] : shard.workers) all.emplace_back(id, w);
      }
      for (const auto& [id, w] : all) ask(id, w);
      next_heartbeat = Clock::now() + std::chrono::milliseconds(static_cast<int>(kHeartbeatS * 1000));
    }
    protocol::Assignment a;
    {
      std::unique_lock lock(shard.mutex);
      if (!shard.ready.wait_for(lock, std::chrono::milliseconds(20), [&] { return !shard.inbox.empty() || stop_; })) continue;
      if (stop_) break;
      a = std::move(shard.inbox.front());
      shard.inbox.pop_front();
    }
    ++assignments_;
    protocol::ResultBatch b;
    b.worker.id = a.worker_id;
    b.worker.host = "sim-host";
    b.worker.build_version = "ingest-bench";
    b.model_version = HOPSWEEP_MODEL_VERSION;
    b.sweep_id = a.sweep_id;
    b.job = a.job;
    b.attempt = a.attempt;
    b.begin = a.begin;
    b.last = true;
    const std::shared_ptr<const std::vector<std::uint8_t>> packed = Answer(a);
    b.samples = *packed;
    const std::uint64_t n = protocol::PackedSampleCount(*packed);
    wire::Encode(std::move(b), message);
    wire_bytes_ += type.getSerializedSizeProvider(&message)();
    shard.results->write(&message);
    ++batches_;
    samples_ += n;
    Shard::Logical now;
    {
      std::lock_guard lock(shard.mutex);
      Shard::Logical& w = shard.workers[a.worker_id];
      --w.held;
      now = w;
    }
    ask(a.worker_id, now);
  }
}

std::shared_ptr<const std::vector<std::uint8_t>> SimulatedFleet::Answer(const protocol::Assignment& a) {
  std::shared_ptr<const spec::SweepSpec> spec;
  {
    std::lock_guard lock(cache_mutex_);
    if (a.offsets.empty()) {
      if (auto it = whole_jobs_.find(a.end - a.begin); it != whole_jobs_.end()) return it->second;
    }
    auto& slot = specs_[a.sweep_id];
    if (!slot) slot = std::make_shared<const spec::SweepSpec>(spec::ParseSpec(a.spec_text, a.sweep_id, {UINT64_MAX, UINT64_MAX}));
    spec = slot;
  }
  protocol::SampleColumns columns;
  columns.Clear(pool_.field_count);
  spec::PointCursor points(*spec);
  const std::uint64_t n = a.offsets.empty() ? a.end - a.begin : a.offsets.size();
  for (std::uint64_t i = 0; i < n; ++i) {
    const auto offset = static_cast<std::uint32_t>(a.offsets.empty() ? i : a.offsets[i]);
    const std::size_t row = (a.begin + offset) % pool_.size();
    columns.Append(offset, points.At(a.begin + offset).gait.touchdown_angle_rad, pool_.statuses[row],
                   protocol::SampleRole::kGridPoint, pool_.wall_time_us[row], pool_.row_values(row), pool_.message(row));
  }
  auto packed = std::make_shared<const std::vector<std::uint8_t>>(protocol::Pack(columns));
  if (a.offsets.empty()) {
    std::lock_guard lock(cache_mutex_);
    whole_jobs_[a.end - a.begin] = packed;
  }
  return packed;
}

std::string SimulatedFleet::Submit(const std::string& spec_text, double timeout_s) {
  Shard& s = *shards_.front();
  const protocol::ControlRequest request{"ingest-bench", "submit-1", protocol::ControlCommand::kSubmit, "bench", spec_text};
  msg::ControlRequest m;
  wire::Encode(request, m);
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));
  auto resend = Clock::now();
  while (Clock::now() < deadline) {
    if (Clock::now() >= resend) {
      s.controls->write(&m);
      resend = Clock::now() + std::chrono::seconds(1);
    }
    msg::ControlReply r;
    fdds::SampleInfo info;
    while (s.replies->take_next_sample(&r, &info) == ReturnCode_t::RETCODE_OK) {
      protocol::ControlReply reply;
      if (!info.valid_data || wire::Decode(r, reply) != wire::Decoded::kOk || reply.request_id != "submit-1") continue;
      if (!reply.ok) throw std::runtime_error("submit refused: " + reply.error);
      const auto at = reply.body.find("\"sweep_id\":\"");
      if (at == std::string::npos) throw std::runtime_error("submit reply without a sweep id: " + reply.body);
      const auto from = at + 12;
      return reply.body.substr(from, reply.body.find('"', from) - from);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  throw std::runtime_error("no coordinator answered the submit");
}

std::optional<protocol::Progress> SimulatedFleet::WaitProgress(const std::string& sweep_id, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(static_cast<long long>(timeout_s * 1000));
  std::optional<protocol::Progress> latest;
  while (!latest && Clock::now() < deadline) {
    msg::Progress m;
    fdds::SampleInfo info;
    while (shards_.front()->progress->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      protocol::Progress p;
      if (info.valid_data && wire::Decode(m, p) == wire::Decoded::kOk && p.sweep_id == sweep_id) latest = p;
    }
    if (!latest) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return latest;
}

FleetCounts SimulatedFleet::counts() const {
  return {assignments_.load(), batches_.load(), samples_.load(), wire_bytes_.load()};
}

}  // namespace hopsweep::bench
