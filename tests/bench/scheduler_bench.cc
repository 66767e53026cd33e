// The coordinator's loop-thread cost per sample, without DDS: the real Scheduler and the real
// SQLite store (a fresh file) on one thread, fed by an in-process worker that answers every
// assignment at once with outputs shaped like real ones (non-integral doubles, status "ok").
// It isolates what issue 3's "coordinator CPU" target spends outside Fast DDS.
//   scheduler_bench SPEC [DB_DIR [COMMIT_INTERVAL_S]]  ->  prints "points cpu_seconds us_per_sample"
// COMMIT_INTERVAL_S defaults to the coordinator's (CoordinatorOptions::commit_interval_s).
// Run under `valgrind --tool=callgrind` for an instruction count that other load cannot move.
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "coordinator/coordinator.h"
#include "coordinator/job_transport.h"
#include "worker/job_runner.h"
#include "coordinator/scheduler.h"
#include "core/store/results_store.h"
#include "core/model/sample_fields.h"

namespace {

using namespace hopsweep;

class InboxTransport : public coordinator::JobTransport {
 public:
  void Assign(const protocol::Assignment& assignment) override { inbox.push_back(assignment); }
  std::vector<protocol::Assignment> inbox;
};

// Batches as a worker sends them: up to worker::kBatchSamples per message.
using worker::kBatchSamples;

// A fabricated sample of point idx, at its grid angle, appended to `out`.
void AppendFabricated(spec::PointCursor& points, std::uint64_t idx, std::uint32_t offset, protocol::SampleColumns& out) {
  std::vector<double> values(model::SampleFields().size());
  for (std::size_t f = 0; f < values.size(); ++f) {
    values[f] = 1.0 + 0.37 * static_cast<double>(f) + 1e-6 * static_cast<double>(idx);
  }
  out.Append(offset, points.At(idx).gait.touchdown_angle_rad, model::SampleStatus::kOk,
             protocol::SampleRole::kGridPoint, 110.25f, values, "");
}

double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SPEC [DB_DIR]\n", argv[0]);
    return 2;
  }
  std::ifstream file(argv[1]);
  std::stringstream text;
  text << file.rdbuf();
  const std::string dir = argc > 2 ? argv[2] : "/tmp";
  const std::string db = dir + "/scheduler_bench_" + std::to_string(getpid()) + ".db";

  std::uint64_t points = 0;
  double cpu = 0;
  {
    store::ResultsStore results(db, store::ResultsStore::Access::kWrite);
    results.SetCommitInterval(argc > 3 ? std::stod(argv[3]) : coordinator::CoordinatorOptions{}.commit_interval_s);
    InboxTransport transport;
    coordinator::Scheduler scheduler(results, transport, {});
    const protocol::WorkerInfo worker{"bench-worker", "bench-host", "bench-build", 1};
    const double start = CpuSeconds();
    double now = 1.0;
    const coordinator::SubmitResult submitted = scheduler.Submit(text.str(), "bench", now);
    if (!submitted.ok) {
      std::fprintf(stderr, "spec rejected: %s\n", submitted.error.c_str());
      return 2;
    }
    std::uint64_t received = 0;
    double pack_cpu = 0;
    const spec::SweepSpec spec = spec::ParseSpec(text.str(), "bench", {});
    spec::PointCursor cursor(spec);
    while (!scheduler.IsFinished(submitted.sweep_id)) {
      now += 0.001;
      scheduler.OnWorkRequest({worker, 2, received, {}, {}, {}}, now);
      scheduler.Tick(now);
      results.CommitIfDue();
      std::vector<protocol::Assignment> jobs;
      jobs.swap(transport.inbox);
      if (jobs.empty()) break;
      for (const protocol::Assignment& a : jobs) {
        ++received;
        protocol::ResultBatch header;
        header.worker = {a.worker_id, worker.host, worker.build_version, 0};
        header.model_version = HOPSWEEP_MODEL_VERSION;
        header.sweep_id = a.sweep_id;
        header.job = a.job;
        header.attempt = a.attempt;
        header.begin = a.begin;
        protocol::SampleColumns samples;
        samples.Clear(model::SampleFields().size());
        const std::uint64_t n = a.offsets.empty() ? a.end - a.begin : a.offsets.size();
        for (std::uint64_t i = 0; i < n; ++i) {
          const auto offset = static_cast<std::uint32_t>(a.offsets.empty() ? i : a.offsets[i]);
          AppendFabricated(cursor, a.begin + offset, offset, samples);
          const bool last = i + 1 == n;
          if (samples.size() == kBatchSamples || last) {
            protocol::ResultBatch batch = header;
            batch.last = last;
            const double pack_start = CpuSeconds();
            batch.samples = protocol::Pack(samples);  // as a worker packs it: not the coordinator's cost
            pack_cpu += CpuSeconds() - pack_start;
            points += samples.size();
            scheduler.OnResults(std::move(batch), now);  // as the coordinator's loop hands it over
            samples.Clear(model::SampleFields().size());
          }
        }
      }
    }
    cpu = CpuSeconds() - start - pack_cpu;
    if (!scheduler.IsFinished(submitted.sweep_id)) {
      std::fprintf(stderr, "sweep did not finish\n");
      return 1;
    }
  }
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);
  std::printf("%llu %.3f %.2f\n", static_cast<unsigned long long>(points), cpu,
              1e6 * cpu / static_cast<double>(points));
  return 0;
}
