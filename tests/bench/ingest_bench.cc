// Capacity benchmark of one coordinator (docs/benchmarks.md, docs/scale.md): the real
// hopsweep-coordinator, over real Fast DDS on this machine (loopback profile, a private domain),
// fed by simulated workers that answer every assignment at once with real samples replayed.
//   build/tests/bench/ingest_bench [--points 1e7] [--workers 200] [--participants 4] ...
// With no arguments it runs the headline configuration. The last line of output is one JSON
// object: samples_per_s, coordinator_cpu_us_per_sample, db_bytes_per_sample,
// wire_bytes_per_sample, coordinator_peak_rss_mb, points, workers, exactly_once.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "core/spec/job_plan.h"
#include "core/spec/sweep_spec.h"
#include "core/store/results_store.h"
#include "tests/bench/ingest/coordinator_process.h"
#include "tests/bench/ingest/simulated_fleet.h"
#include "worker/job_runner.h"

namespace {

using namespace hopsweep;
using Clock = std::chrono::steady_clock;

struct Options {
  double points = 1e7;
  int workers = 200;
  int participants = 4;
  std::string dir = "/tmp";
  std::string coordinator;
  std::string profile = HOPSWEEP_SOURCE_DIR "/deploy/dds/hopsweep-local.xml";
  int domain = -1;
  bool keep_db = false;
  double timeout_s = 1800;
};

// A SLIP grid of about `points` points: 100 touchdown angles per cell over an m x k x h block.
std::string SpecText(double points) {
  const double cells = std::max(1.0, std::round(points / 100.0));
  const int a = std::max(1, static_cast<int>(std::round(std::cbrt(cells))));
  const int b = std::max(1, static_cast<int>(std::round(std::sqrt(cells / a))));
  const int c = std::max(1, static_cast<int>(std::round(cells / (static_cast<double>(a) * b))));
  char text[512];
  std::snprintf(text, sizeof text,
                "name = \"ingest-bench\"\nmodel = \"slip\"\n[robot]\n"
                "m = { linspace = [5.0, 30.0, %d] }\nk = { linspace = [4000.0, 20000.0, %d] }\n"
                "h = { linspace = [0.56, 0.9, %d] }\nL = 0.5\n"
                "theta0 = { linspace = [5.0, 34.7, 100] }\n[solver]\nrtol = 1e-9\n",
                a, b, c);
  return text;
}

// Real samples of the sweep's own first jobs: what the simulated workers replay.
std::vector<protocol::ResultSample> RealSamples(const spec::SweepSpec& spec) {
  std::vector<protocol::ResultSample> pool;
  model::Workspace workspace;
  const spec::JobRange first = spec::JobAt(spec, 0);
  worker::RunJob(spec, first.begin, first.end, {}, workspace,
                 [&](std::vector<protocol::ResultSample>&& samples, std::vector<protocol::SearchOutcome>&&, bool) {
                   for (auto& s : samples) pool.push_back(std::move(s));
                 });
  return pool;
}

// Every point of the sweep stored exactly once: read back in grid order, idx 0, 1, ... total-1.
bool ExactlyOnce(const std::string& db, const std::string& sweep_id, std::uint64_t total, double& read_s) {
  const auto start = Clock::now();
  store::ResultsStore store(db, store::ResultsStore::Access::kRead);
  std::uint64_t next = 0;
  bool ok = true;
  store.ForEachSample(sweep_id, {}, [&](const store::StoredCell&, const store::StoredSample& s) {
    if (s.idx != next) ok = false;
    ++next;
  });
  read_s = std::chrono::duration<double>(Clock::now() - start).count();
  return ok && next == total && store.Counts(sweep_id).done == total;
}

std::string DefaultCoordinator(const char* argv0) {
  const std::filesystem::path self = std::filesystem::canonical(std::filesystem::path(argv0));
  return (self.parent_path() / "../../coordinator/hopsweep-coordinator").lexically_normal().string();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app("ingest_bench: capacity of one hopsweep coordinator fed by simulated workers");
  app.add_option("--points", o.points, "grid points (default 1e7)")->check(CLI::Range(1e3, 1e9));
  app.add_option("--workers", o.workers, "simulated workers (default 200)")->check(CLI::Range(1, 1000));
  app.add_option("--participants", o.participants, "DDS participants carrying them (default 4)")->check(CLI::Range(1, 64));
  app.add_option("--dir", o.dir, "folder for the results database (default /tmp)");
  app.add_option("--coordinator", o.coordinator, "hopsweep-coordinator program (default: the build tree's)");
  app.add_option("--dds-profile", o.profile, "Fast DDS profile (default deploy/dds/hopsweep-local.xml)");
  app.add_option("--domain", o.domain, "DDS domain (default 150 + pid % 50)");
  app.add_flag("--keep-db", o.keep_db, "keep the results database");
  CLI11_PARSE(app, argc, argv);
  if (o.coordinator.empty()) o.coordinator = DefaultCoordinator(argv[0]);
  if (o.domain < 0) o.domain = 150 + static_cast<int>(getpid() % 50);
  const std::string db = o.dir + "/ingest_bench_" + std::to_string(getpid()) + ".db";

  const std::string text = SpecText(o.points);
  const spec::SweepSpec spec = spec::ParseSpec(text, "ingest-bench", {UINT64_MAX, UINT64_MAX});
  std::fprintf(stderr, "ingest_bench: %llu points in %llu jobs, %d simulated workers on %d participants\n",
               static_cast<unsigned long long>(spec.total_points), static_cast<unsigned long long>(spec::JobCount(spec)),
               o.workers, o.participants);
  std::vector<protocol::ResultSample> pool = RealSamples(spec);

  bench::CoordinatorProcess coordinator(
      o.coordinator,
      {"--db", db, "--domain", std::to_string(o.domain), "--dds-profile", o.profile, "--lease-ms", "600000",
       "--max-points", "1000000000"},
      db + ".log");
  bench::FleetOptions fleet_options;
  fleet_options.workers = o.workers;
  fleet_options.participants = o.participants;
  fleet_options.dds = {o.profile, o.domain};
  bench::SimulatedFleet fleet(fleet_options, std::move(pool));

  const std::string sweep_id = fleet.Submit(text, 30);
  const long long cpu0 = coordinator.CpuNs();
  const auto t0 = Clock::now();
  std::uint64_t done = 0;
  auto last_report = t0;
  while (done < spec.total_points) {
    const auto p = fleet.WaitProgress(sweep_id, 30);
    if (!p || !coordinator.Alive()) {
      std::fprintf(stderr, "ingest_bench: no progress from the coordinator (see %s.log)\n", db.c_str());
      return 1;
    }
    done = p->done;
    if (Clock::now() - last_report > std::chrono::seconds(5)) {
      std::fprintf(stderr, "  %llu / %llu stored, %.0f samples/s\n", static_cast<unsigned long long>(done),
                   static_cast<unsigned long long>(spec.total_points), p->samples_per_s);
      last_report = Clock::now();
    }
    if (std::chrono::duration<double>(Clock::now() - t0).count() > o.timeout_s) {
      std::fprintf(stderr, "ingest_bench: timed out\n");
      return 1;
    }
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const long long cpu1 = coordinator.CpuNs();
  const double rss_mb = coordinator.PeakRssMb();
  const bench::FleetCounts counts = fleet.counts();
  coordinator.Stop();
  double read_s = 0;
  const bool once = ExactlyOnce(db, sweep_id, spec.total_points, read_s);
  std::uintmax_t db_bytes = 0;
  for (const char* suffix : {"", "-wal"}) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(db + suffix, ec);
    if (!ec) db_bytes += size;
  }
  if (!o.keep_db) {
    for (const char* suffix : {"", "-wal", "-shm", ".log"}) std::filesystem::remove(db + suffix);
  }
  const double n = static_cast<double>(spec.total_points);
  std::fprintf(stderr, "ingest_bench: read back in %.1f s; %llu assignments, %llu batches\n", read_s,
               static_cast<unsigned long long>(counts.assignments), static_cast<unsigned long long>(counts.batches));
  std::printf(
      "{\"samples_per_s\":%.0f,\"coordinator_cpu_us_per_sample\":%.3f,\"db_bytes_per_sample\":%.1f,"
      "\"wire_bytes_per_sample\":%.1f,\"coordinator_peak_rss_mb\":%.1f,\"points\":%llu,\"workers\":%d,"
      "\"exactly_once\":%s,\"wall_s\":%.2f,\"read_back_s\":%.1f}\n",
      n / wall_s, 1e-3 * static_cast<double>(cpu1 - cpu0) / n, static_cast<double>(db_bytes) / n,
      static_cast<double>(counts.wire_bytes) / static_cast<double>(std::max<std::uint64_t>(1, counts.samples)), rss_mb,
      static_cast<unsigned long long>(spec.total_points), o.workers, once ? "true" : "false", wall_s, read_s);
  return once ? 0 : 1;
}
