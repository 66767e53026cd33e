#include "core/protocol/control_bodies.h"

#include <string_view>
#include <tuple>

#include "core/protocol/states.h"

// Each body's keys, in order, in one table; to_json and from_json both walk it.

namespace hopsweep::protocol {
namespace {

// A key and the member it names.
template <class T, class M>
struct Field {
  std::string_view key;
  M T::*member;
};

// A key whose value is computed from the others: written, never read.
template <class T, class Get>
struct Derived {
  std::string_view key;
  Get get;
};

template <class T, class M>
void Write(Json& j, const T& v, const Field<T, M>& f) {
  j[std::string(f.key)] = v.*f.member;
}
template <class T, class Get>
void Write(Json& j, const T& v, const Derived<T, Get>& f) {
  j[std::string(f.key)] = f.get(v);
}
template <class T, class M>
void Read(const Json& j, T& v, const Field<T, M>& f) {
  j.at(std::string(f.key)).get_to(v.*f.member);
}
template <class T, class Get>
void Read(const Json&, T&, const Derived<T, Get>&) {}

template <class T, class Table>
void WriteAll(Json& j, const T& v, const Table& table) {
  j = Json::object();
  std::apply([&](const auto&... f) { (Write(j, v, f), ...); }, table);
}
template <class T, class Table>
void ReadAll(const Json& j, T& v, const Table& table) {
  std::apply([&](const auto&... f) { (Read(j, v, f), ...); }, table);
}

// Alphabetical, as the coordinator's unordered JSON has always sent them.
const auto kSubmitFields = std::tuple{Field{"jobs", &SubmitReply::jobs}, Field{"sweep_id", &SubmitReply::sweep_id},
                                      Field{"total", &SubmitReply::total}};
const auto kRetryFields = std::tuple{Field{"retried_jobs", &RetryReply::retried_jobs},
                                     Field{"sweep_id", &RetryReply::sweep_id}};
const auto kDesignFields = std::tuple{Field{"design_id", &DesignReply::design_id}};
const auto kIgnoredFields = std::tuple{
    Field{"wrong_version", &IgnoredMessages::wrong_version}, Field{"malformed", &IgnoredMessages::malformed},
    Field{"stale", &IgnoredMessages::stale}, Field{"not_holder", &IgnoredMessages::not_holder},
    Field{"wrong_model", &IgnoredMessages::wrong_model}};
const auto kRefusedFields = std::tuple{
    Field{"work_requests", &RefusedMessages::work_requests}, Field{"results", &RefusedMessages::results},
    Field{"controls", &RefusedMessages::controls}, Field{"foreign_worker_ids", &RefusedMessages::foreign_worker_ids}};
const auto kWorkerFields = std::tuple{
    Field{"id", &WorkerRow::id},
    Field{"host", &WorkerRow::host},
    Field{"threads", &WorkerRow::threads},
    Field{"build_version", &WorkerRow::build_version},
    Field{"samples_per_s", &WorkerRow::samples_per_s},
    Field{"last_seen_s", &WorkerRow::last_seen_s},
    Field{"held_jobs", &WorkerRow::held_jobs}};
const auto kProgressFields = std::tuple{
    Field{"id", &Progress::sweep_id},
    Field{"name", &Progress::name},
    Field{"owner", &Progress::owner},
    Field{"state", &Progress::state},
    Field{"total", &Progress::total},
    Field{"done", &Progress::done},
    Field{"failed", &Progress::failed},
    Field{"duplicates", &Progress::duplicates},
    Field{"refused_samples", &Progress::refused_samples},
    Derived<Progress, std::uint64_t (*)(const Progress&)>{
        "recomputed_samples", [](const Progress& p) { return p.duplicates + p.refused_samples; }},
    Field{"recomputed", &Progress::recomputed},
    Field{"quarantined_jobs", &Progress::quarantined_jobs},
    Field{"samples_per_s", &Progress::samples_per_s},
    Field{"eta_s", &Progress::eta_s},
    Field{"message", &Progress::message}};
const auto kStatusFields = std::tuple{
    Field{"workers_alive", &StatusReply::workers_alive},
    Field{"sweeps", &StatusReply::sweeps},
    Field{"ignored_messages", &StatusReply::ignored_messages},
    Field{"duplicates", &StatusReply::duplicates},
    Field{"rewritten_samples", &StatusReply::rewritten_samples},
    Field{"refused_samples", &StatusReply::refused_samples},
    Field{"reissued_jobs", &StatusReply::reissued_jobs},
    Field{"reused_points", &StatusReply::reused_points},
    Field{"resent_assignments", &StatusReply::resent_assignments},
    Field{"released_jobs", &StatusReply::released_jobs},
    Field{"adopted_jobs", &StatusReply::adopted_jobs},
    Field{"earlier_holder_batches", &StatusReply::earlier_holder_batches},
    Field{"dropped_jobs", &StatusReply::dropped_jobs},
    Field{"crash_reports", &StatusReply::crash_reports},
    Field{"verified_jobs", &StatusReply::verified_jobs},
    Field{"verify_mismatches", &StatusReply::verify_mismatches},
    Field{"verify_samples", &StatusReply::verify_samples},
    Field{"refused_messages", &StatusReply::refused_messages},
    Field{"unauthenticated_participants", &StatusReply::unauthenticated_participants},
    Field{"workers", &StatusReply::workers}};
const auto kSweepSummaryFields = std::tuple{
    Field{"id", &SweepSummary::id},
    Field{"name", &SweepSummary::name},
    Field{"state", &SweepSummary::state},
    Field{"total", &SweepSummary::total},
    Field{"done", &SweepSummary::done},
    Field{"failed", &SweepSummary::failed},
    Field{"duplicates", &SweepSummary::duplicates},
    Field{"refused_samples", &SweepSummary::refused_samples},
    Derived<SweepSummary, std::uint64_t (*)(const SweepSummary&)>{
        "recomputed_samples", [](const SweepSummary& s) { return s.duplicates + s.refused_samples; }},
    Field{"created_at", &SweepSummary::created_at},
    Field{"finished_at", &SweepSummary::finished_at},
    Field{"message", &SweepSummary::message},
    Field{"owner", &SweepSummary::owner}};
const auto kQueryHeaderFields = std::tuple{Field{"columns", &QueryHeader::columns}};

}  // namespace

void to_json(Json& j, SweepState state) { j = std::string(Name(state)); }

void from_json(const Json& j, SweepState& state) {
  state = ParseSweepState(j.get<std::string>()).value_or(SweepState::kDone);
}

void to_json(Json& j, const SubmitReply& r) { WriteAll(j, r, kSubmitFields); }
void from_json(const Json& j, SubmitReply& r) { ReadAll(j, r, kSubmitFields); }
void to_json(Json& j, const RetryReply& r) { WriteAll(j, r, kRetryFields); }
void from_json(const Json& j, RetryReply& r) { ReadAll(j, r, kRetryFields); }
void to_json(Json& j, const DesignReply& r) { WriteAll(j, r, kDesignFields); }
void from_json(const Json& j, DesignReply& r) { ReadAll(j, r, kDesignFields); }
void to_json(Json& j, const IgnoredMessages& m) { WriteAll(j, m, kIgnoredFields); }
void from_json(const Json& j, IgnoredMessages& m) { ReadAll(j, m, kIgnoredFields); }
void to_json(Json& j, const RefusedMessages& m) { WriteAll(j, m, kRefusedFields); }
void from_json(const Json& j, RefusedMessages& m) { ReadAll(j, m, kRefusedFields); }
void to_json(Json& j, const WorkerRow& w) { WriteAll(j, w, kWorkerFields); }
void from_json(const Json& j, WorkerRow& w) { ReadAll(j, w, kWorkerFields); }
void to_json(Json& j, const Progress& p) { WriteAll(j, p, kProgressFields); }
void from_json(const Json& j, Progress& p) { ReadAll(j, p, kProgressFields); }
void to_json(Json& j, const StatusReply& r) { WriteAll(j, r, kStatusFields); }
void from_json(const Json& j, StatusReply& r) { ReadAll(j, r, kStatusFields); }
void to_json(Json& j, const SweepSummary& s) { WriteAll(j, s, kSweepSummaryFields); }
void from_json(const Json& j, SweepSummary& s) { ReadAll(j, s, kSweepSummaryFields); }
void to_json(Json& j, const QueryHeader& h) { WriteAll(j, h, kQueryHeaderFields); }
void from_json(const Json& j, QueryHeader& h) { ReadAll(j, h, kQueryHeaderFields); }

}  // namespace hopsweep::protocol
