#pragma once

#include <cstdint>
#include <string_view>

// Which jobs of a sweep are computed twice ([verify] fraction, docs/sweep-spec.md): chosen from
// the sweep id and the job number alone, so a restarted coordinator chooses the same ones, and
// spread evenly (a hash, not every n-th job, so a worker cannot tell which of its jobs are checked
// from their numbers).

namespace hopsweep::spec {

// Whether job `job` of sweep `sweep_id` is verified at `fraction` (0: none, 1: every job).
bool IsVerifiedJob(std::string_view sweep_id, std::uint64_t job, double fraction);

}  // namespace hopsweep::spec
