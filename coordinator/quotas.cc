#include "coordinator/quotas.h"

namespace hopsweep::coordinator {

std::optional<std::string> QuotaRefusal(const Quotas& quotas, const std::string& owner, std::uint64_t points,
                                        const std::vector<protocol::Progress>& sweeps) {
  std::uint32_t running = 0;
  std::uint64_t queued = 0;
  for (const protocol::Progress& p : sweeps) {
    if (p.owner != owner || p.state != protocol::SweepState::kRunning) continue;
    ++running;
    queued += p.total > p.done ? p.total - p.done : 0;
  }
  const std::string who = owner.empty() ? "this coordinator (unsecured: one owner for all)" : owner;
  if (quotas.max_running_sweeps != 0 && running >= quotas.max_running_sweeps) {
    return "quota: " + who + " has " + std::to_string(running) + " running sweep(s), at most " +
           std::to_string(quotas.max_running_sweeps) + " allowed (hopsweep-coordinator --max-running-sweeps); "
           "wait for one to end or cancel one";
  }
  if (quotas.max_queued_points != 0 && queued + points > quotas.max_queued_points) {
    return "quota: this sweep's " + std::to_string(points) + " points beside the " + std::to_string(queued) +
           " still to compute in " + who + "'s running sweeps exceed the " + std::to_string(quotas.max_queued_points) +
           " allowed (hopsweep-coordinator --max-queued-points)";
  }
  return std::nullopt;
}

}  // namespace hopsweep::coordinator
