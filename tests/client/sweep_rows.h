#pragma once

#include <string>

#include "core/spec/sweep_spec.h"
#include "core/store/results_store.h"

// The sweep row of a finished sweep of `spec`, for the client tests that write their own sweeps.

namespace hopsweep::testing {

inline store::SweepRow DoneSweepRow(const std::string& id, const spec::SweepSpec& spec) {
  store::SweepRow row;
  row.id = id;
  row.name = spec.name;
  row.spec_text = spec.text;
  row.state = protocol::SweepState::kDone;
  row.total = spec.total_points;
  row.job_size = 64;
  row.created_at = 1000.0;
  return row;
}

}  // namespace hopsweep::testing
