#include "idl/wire.h"

#include <cmath>
#include <limits>

namespace hopsweep::wire {
namespace {

// The numbers enums travel as. Fixed: a build that renumbers would misread older peers. (The
// samples' statuses and roles travel inside the packed block: sample_block.cc.)
static_assert(static_cast<int>(model::OptimumStatus::kOk) == 0 &&
              static_cast<int>(model::OptimumStatus::kNoGait) == 1 &&
              static_cast<int>(model::OptimumStatus::kMotorInfeasible) == 2);
constexpr std::uint8_t kLastOptimumStatus = 2;
constexpr std::uint8_t kLastSweepState = static_cast<std::uint8_t>(protocol::SweepState::kIncomplete);

template <typename Enum>
std::uint8_t Number(Enum e) {
  return static_cast<std::uint8_t>(e);
}

template <typename Message>
bool OtherVersion(const Message& m) {
  return m.protocol_version() != msg::PROTOCOL_VERSION;
}

}  // namespace

void Encode(const protocol::WorkRequest& in, msg::WorkRequest& out) {
  out.protocol_version(msg::PROTOCOL_VERSION);
  out.worker_id(in.worker.id);
  out.host(in.worker.host);
  out.build_version(in.worker.build_version);
  out.threads(in.worker.threads);
  out.credits(in.credits);
  out.received_jobs(in.received_jobs);
  auto refs = [](const std::vector<protocol::JobRef>& from, std::vector<msg::JobRef>& to) {
    to.resize(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) {
      to[i].sweep_id(from[i].sweep_id);
      to[i].job(from[i].job);
      to[i].attempt(from[i].attempt);
    }
  };
  refs(in.held, out.held());
  refs(in.released, out.released());
  refs(in.crashed, out.crashed());
  out.specs(in.specs);
}

Decoded Decode(msg::WorkRequest& in, protocol::WorkRequest& out) {
  if (OtherVersion(in)) return Decoded::kWrongVersion;
  if (in.worker_id().empty() || in.threads() == 0) return Decoded::kMalformed;
  out.worker = {std::move(in.worker_id()), std::move(in.host()), std::move(in.build_version()), in.threads()};
  out.credits = in.credits();
  out.received_jobs = in.received_jobs();
  auto refs = [](std::vector<msg::JobRef>& from, std::vector<protocol::JobRef>& to) {
    to.clear();
    to.reserve(from.size());
    for (msg::JobRef& r : from) to.push_back({std::move(r.sweep_id()), r.job(), r.attempt()});
  };
  refs(in.held(), out.held);
  refs(in.released(), out.released);
  refs(in.crashed(), out.crashed);
  out.specs = std::move(in.specs());
  return Decoded::kOk;
}

void Encode(const protocol::Assignment& in, msg::JobAssignment& out) {
  out.protocol_version(msg::PROTOCOL_VERSION);
  out.worker_id(in.worker_id);
  out.sweep_id(in.sweep_id);
  out.job(in.job);
  out.attempt(in.attempt);
  out.begin(in.begin);
  out.end(in.end);
  out.offsets(in.offsets);
  out.spec_toml(in.spec_text);
  out.lease_ms(in.lease_ms);
  out.drop(in.drop);
}

Decoded Decode(msg::JobAssignment& in, protocol::Assignment& out) {
  if (OtherVersion(in)) return Decoded::kWrongVersion;
  if (in.end() <= in.begin() || in.sweep_id().empty()) return Decoded::kMalformed;
  out.worker_id = std::move(in.worker_id());
  out.sweep_id = std::move(in.sweep_id());
  out.job = in.job();
  out.attempt = in.attempt();
  out.begin = in.begin();
  out.end = in.end();
  out.offsets = std::move(in.offsets());
  out.spec_text = std::move(in.spec_toml());
  out.lease_ms = in.lease_ms();
  out.drop = in.drop();
  return Decoded::kOk;
}

void Encode(protocol::ResultBatch&& in, msg::ResultBatch& out) {
  out.protocol_version(msg::PROTOCOL_VERSION);
  out.worker_id(std::move(in.worker.id));
  out.host(std::move(in.worker.host));
  out.build_version(std::move(in.worker.build_version));
  out.model_version(in.model_version);
  out.sweep_id(std::move(in.sweep_id));
  out.job(in.job);
  out.attempt(in.attempt);
  out.begin(in.begin);
  out.last(in.last);
  out.samples(std::move(in.samples));
  out.optima().resize(in.optima.size());
  for (std::size_t i = 0; i < in.optima.size(); ++i) {
    const protocol::SearchOutcome& o = in.optima[i];
    msg::OptimumRecord& r = out.optima()[i];
    r.offset(o.offset);
    r.status(Number(o.status));
    r.theta0_opt_rad(o.theta0_opt_rad);
    r.theta0_unconstrained_rad(o.theta0_unconstrained_rad);
    // The wire has no optional double: NaN stands for "the motor never saturates".
    r.theta0_crit_rad(o.theta0_crit_rad.value_or(std::numeric_limits<double>::quiet_NaN()));
    r.motor_constraint_active(o.motor_constraint_active);
    r.on_scan_edge(o.on_scan_edge);
    r.samples(o.samples);
  }
  out.rewritten(in.rewritten);
}

Decoded Decode(msg::ResultBatch& in, protocol::ResultBatch& out) {
  if (OtherVersion(in)) return Decoded::kWrongVersion;
  // The samples are unpacked (and checked) by their receiver, which stores them as they are.
  if (in.worker_id().empty() || protocol::PackedSampleCount(in.samples()) == 0) return Decoded::kMalformed;
  out.worker = {std::move(in.worker_id()), std::move(in.host()), std::move(in.build_version()), 0};
  out.model_version = in.model_version();
  out.sweep_id = std::move(in.sweep_id());
  out.job = in.job();
  out.attempt = in.attempt();
  out.begin = in.begin();
  out.last = in.last();
  out.samples = std::move(in.samples());
  out.optima.clear();
  out.optima.reserve(in.optima().size());
  for (const msg::OptimumRecord& o : in.optima()) {
    if (o.status() > kLastOptimumStatus) return Decoded::kMalformed;
    const double crit = o.theta0_crit_rad();
    out.optima.push_back({o.offset(), static_cast<model::OptimumStatus>(o.status()), o.theta0_opt_rad(),
                          o.theta0_unconstrained_rad(), std::isnan(crit) ? std::nullopt : std::optional(crit),
                          o.motor_constraint_active(), o.on_scan_edge(), o.samples()});
  }
  out.rewritten = in.rewritten();
  return Decoded::kOk;
}

void Encode(const protocol::ControlRequest& in, msg::ControlRequest& out) {
  out.protocol_version(msg::PROTOCOL_VERSION);
  out.client_id(in.client_id);
  out.request_id(in.request_id);
  out.command(std::string(protocol::Name(in.command)));
  out.sweep_id(in.sweep_id);
  out.argument(in.argument);
}

Decoded Decode(msg::ControlRequest& in, protocol::ControlRequest& out) {
  if (OtherVersion(in)) return Decoded::kWrongVersion;
  out.client_id = std::move(in.client_id());
  out.request_id = std::move(in.request_id());
  out.sweep_id = std::move(in.sweep_id());
  out.argument = std::move(in.argument());
  const std::optional<protocol::ControlCommand> command = protocol::ParseControlCommand(in.command());
  if (!command) return Decoded::kUnknownCommand;
  out.command = *command;
  return Decoded::kOk;
}

void Encode(const protocol::ControlReply& in, msg::ControlReply& out) {
  out.protocol_version(msg::PROTOCOL_VERSION);
  out.client_id(in.client_id);
  out.request_id(in.request_id);
  out.ok(in.ok);
  out.error(in.error);
  out.chunk(in.chunk);
  out.last(in.last);
  out.body(in.body);
}

Decoded Decode(msg::ControlReply& in, protocol::ControlReply& out) {
  if (OtherVersion(in)) return Decoded::kWrongVersion;
  out.client_id = std::move(in.client_id());
  out.request_id = std::move(in.request_id());
  out.ok = in.ok();
  out.error = std::move(in.error());
  out.chunk = in.chunk();
  out.last = in.last();
  out.body = std::move(in.body());
  return Decoded::kOk;
}

void Encode(const protocol::Progress& in, msg::Progress& out) {
  out.protocol_version(msg::PROTOCOL_VERSION);
  out.sweep_id(in.sweep_id);
  out.name(in.name);
  out.owner(in.owner);
  out.state(Number(in.state));
  out.total(in.total);
  out.done(in.done);
  out.failed(in.failed);
  out.duplicates(in.duplicates);
  out.quarantined_jobs(in.quarantined_jobs);
  out.workers_alive(in.workers_alive);
  out.samples_per_s(in.samples_per_s);
  out.eta_s(in.eta_s);
  out.message(in.message);
  out.refused_samples(in.refused_samples);
  out.recomputed(in.recomputed);
}

Decoded Decode(msg::Progress& in, protocol::Progress& out) {
  if (OtherVersion(in)) return Decoded::kWrongVersion;
  if (in.state() > kLastSweepState || in.sweep_id().empty()) return Decoded::kMalformed;
  out.sweep_id = std::move(in.sweep_id());
  out.name = std::move(in.name());
  out.owner = std::move(in.owner());
  out.state = static_cast<protocol::SweepState>(in.state());
  out.total = in.total();
  out.done = in.done();
  out.failed = in.failed();
  out.duplicates = in.duplicates();
  out.quarantined_jobs = in.quarantined_jobs();
  out.workers_alive = in.workers_alive();
  out.samples_per_s = in.samples_per_s();
  out.eta_s = in.eta_s();
  out.message = std::move(in.message());
  out.refused_samples = in.refused_samples();
  out.recomputed = in.recomputed();
  return Decoded::kOk;
}

}  // namespace hopsweep::wire
