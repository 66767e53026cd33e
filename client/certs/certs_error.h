#pragma once

#include "client/cli/command_error.h"

namespace hopsweep::certs {

// A CA folder or identity that cannot be made as asked: printed as one "hopsweep: error:" line.
class CertsError : public client::CommandError {
 public:
  using client::CommandError::CommandError;
};

}  // namespace hopsweep::certs
