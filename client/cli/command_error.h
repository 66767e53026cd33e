#pragma once

#include "core/model/user_error.h"


// A command that cannot be carried out for a reason the user can act on: the coordinator is not
// reachable, the sweep id is unknown, the coordinator rejected the request. Printed as one
// "hopsweep: error: ..." line with exit code 2, like bad input.

namespace hopsweep::client {

class CommandError : public UserError {
 public:
  using UserError::UserError;
};

}  // namespace hopsweep::client
