#pragma once

#include <stdexcept>

// A command that cannot be carried out for a reason the user can act on: the coordinator is not
// reachable, the sweep id is unknown, the coordinator rejected the request. Printed as one
// "hopsweep: error: ..." line with exit code 2, like bad input.

namespace hopsweep::client {

class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hopsweep::client
