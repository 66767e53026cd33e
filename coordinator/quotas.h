#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/protocol/messages.h"

// Per-owner quotas on what a submit may start, set by the coordinator's operator
// (hopsweep-coordinator --max-running-sweeps, --max-queued-points). An owner is the sweep's
// authenticated requester (its certificate subject); on an unsecured domain every sweep has the
// empty owner, so the quotas bound the whole coordinator.

namespace hopsweep::coordinator {

struct Quotas {
  std::uint32_t max_running_sweeps = 0;  // running sweeps one owner may have; 0: no limit
  std::uint64_t max_queued_points = 0;   // points one owner's running sweeps may still miss; 0: no limit
};

// Why `owner` may not start a sweep of `points` points beside the coordinator's current `sweeps`
// (their progress records); unset when it may. The message names the quota, the owner's count
// and the limit.
std::optional<std::string> QuotaRefusal(const Quotas& quotas, const std::string& owner, std::uint64_t points,
                                        const std::vector<protocol::Progress>& sweeps);

}  // namespace hopsweep::coordinator
