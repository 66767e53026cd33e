#pragma once

#include <cstdint>
#include <string>

#include "idl/participant.h"

// hopsweep_inject's insider modes: a legitimate worker identity misusing what it may send
// (tests/integration/secure_insiders_test.sh, secure_claims_test.sh).

namespace hopsweep::inject {

// For SECONDS, answers every assignment addressed to `victim` at once with results claiming to
// be `victim`'s: each point at its grid angle (so it passes the coordinator's shape checks),
// status ok, every output 1.0 (e_hat = 1.0). Prints how many batches it forged.
int ForgeResults(dds::Participant& p, const std::string& victim, double seconds);

// For SECONDS, a worker `id` that announces 100,000 threads, asks for every job it can get,
// names them all as held (to keep their leases) and computes nothing. Prints how many it held.
int Hoard(dds::Participant& p, const std::string& id, double seconds);
// Made-up worker ids (ID1,ID2,...), each claiming for a few seconds that it crashed computing
// every job 0..JOBS-1 of the sweep (attempt 0), as a worker restarted after a crash reports it.
int ClaimCrashes(dds::Participant& p, const std::string& sweep_id, std::uint64_t jobs, const std::string& ids);

}  // namespace hopsweep::inject
