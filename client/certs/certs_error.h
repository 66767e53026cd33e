#pragma once

#include "core/model/user_error.h"

namespace hopsweep::certs {

// A CA folder or identity that cannot be made as asked: printed as one "hopsweep: error:" line.
class CertsError : public UserError {
 public:
  using UserError::UserError;
};

}  // namespace hopsweep::certs
