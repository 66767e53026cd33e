#pragma once

#include "core/model/user_error.h"

namespace hopsweep::plot {

// A figure that cannot be made from what it was given (no data, too many curves, an axis that
// does not vary, an unknown file type, an unwritable file): the message says what to change.
class PlotError : public UserError {
 public:
  using UserError::UserError;
};

}  // namespace hopsweep::plot
