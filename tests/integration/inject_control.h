#pragma once

#include <string>

#include "idl/participant.h"

// hopsweep_inject control COMMAND CLIENT_ID REQUEST_ID [ARGUMENT]: one control request under ids
// the caller chooses (a sweep id, or for submit a spec file), as an insider who knows or guesses
// another client's ids would send it; prints the first reply with those ids.

namespace hopsweep::inject {

int InjectControl(dds::Participant& p, const std::string& command, const std::string& client_id,
                  const std::string& request_id, const std::string& argument);

}  // namespace hopsweep::inject
