#pragma once

#include <cstdint>
#include <string>
#include <vector>

// What the scheduler exchanges with workers, as plain structs, and the one call it makes to
// reach them. The DDS edge (dds_edge.h) implements JobTransport over the hopsweep topics; the
// scheduler's tests implement it in-process.

namespace hopsweep::coordinator {

struct WorkerInfo {
  std::string id;
  std::string host;
  std::string build_version;
  std::uint32_t threads = 1;
};

struct Assignment {
  std::string worker_id;
  std::string sweep_id;
  std::uint64_t job = 0;
  std::uint32_t attempt = 0;
  std::uint64_t begin = 0;
  std::uint64_t end = 0;
  std::vector<std::uint32_t> offsets;  // empty = every point of [begin, end)
  std::string spec_text;
  std::uint32_t lease_ms = 0;
};

enum class SampleRole : std::uint8_t {
  kGridPoint = 0,    // the point [begin + offset] of the grid
  kEvaluation = 1,   // one of the samples an adaptive search took for cell [begin + offset]
  kOptimum = 2,      // the sample at that search's optimum: what the cell's point records
};

struct ResultSample {
  std::uint32_t offset = 0;
  std::string status;
  std::string message;
  std::vector<double> values;  // model::SampleFields() order
  double wall_time_us = 0;
  double theta0_rad = 0;       // the angle it was computed at
  SampleRole role = SampleRole::kGridPoint;
};

// What an adaptive search found for one cell (theta0 = "optimize").
struct SearchOutcome {
  std::uint32_t offset = 0;
  std::string status;                   // model::OptimumStatus name
  double theta0_opt_rad = 0;
  double theta0_unconstrained_rad = 0;
  double theta0_crit_rad = 0;           // NaN: the motor never saturates in the range
  bool motor_constraint_active = false;
  bool on_scan_edge = false;
  std::uint32_t samples = 0;
};

struct ResultBatchIn {
  std::string worker_id;
  std::string host;
  std::string build_version;
  std::string sweep_id;
  std::uint64_t job = 0;
  std::uint32_t attempt = 0;
  std::uint64_t begin = 0;
  bool last = false;
  std::vector<ResultSample> samples;
  std::vector<SearchOutcome> optima;  // adaptive jobs only
};

class JobTransport {
 public:
  virtual ~JobTransport() = default;
  virtual void Assign(const Assignment& assignment) = 0;
};

}  // namespace hopsweep::coordinator
