#pragma once

#include <string>

#include "idl/participant.h"

// hopsweep_inject's modes that play a worker's part badly (tests/integration/inject.cc lists
// them all). Each returns the process's exit code.

namespace hopsweep::inject {

// A poison job as the coordinator sees it: asks for one job as worker `worker_id`, prints the job
// it got and dies at once (std::_Exit, as kill -9 would), holding that job alone and having run
// nothing else. Exits 1 if no job came within MatchTries().
int TakeAndCrash(dds::Participant& p, const std::string& worker_id);

// A well-formed, wrong result for point 0 of job 0 of the sweep, at that point's exact grid angle
// (read from SPEC, the sweep's spec file), so only the holder check can refuse it: every output
// is 1.0, from worker "forger", which never held the job.
int ForgePointZero(dds::Participant& p, const std::string& sweep_id, const std::string& spec_path);

}  // namespace hopsweep::inject
