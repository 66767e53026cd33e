#pragma once

#include <string>

#include "idl/participant.h"

// hopsweep_inject's modes for secured domains (tests/integration/inject.cc lists them all).
// Each returns the process's exit code; a writer or reader this identity's permissions refuse
// throws dds::DdsError (the injector exits 3).

namespace hopsweep::inject {

// How many 50 ms waits for a match: $HOPSWEEP_INJECT_WAIT_S seconds (default 10), so the
// intruder tests, where nothing ever matches, need not wait 10 s per attempt.
int MatchTries();
// Waits up to MatchTries() for `writer` to match a reader.
bool WaitMatched(eprosima::fastdds::dds::DataWriter* writer);

int InjectCancel(dds::Participant& p, const std::string& sweep_id);
int InjectResults(dds::Participant& p, const std::string& sweep_id);
int InjectProgress(dds::Participant& p, const std::string& sweep_id);
int Listen(dds::Participant& p, double seconds);

}  // namespace hopsweep::inject
