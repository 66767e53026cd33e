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

struct ResultSample {
  std::uint32_t offset = 0;
  std::string status;
  std::string message;
  std::vector<double> values;  // model::SampleFields() order
  double wall_time_us = 0;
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
};

class JobTransport {
 public:
  virtual ~JobTransport() = default;
  virtual void Assign(const Assignment& assignment) = 0;
};

}  // namespace hopsweep::coordinator
