#pragma once

#include <stdexcept>

#include "core/model/user_error.h"

namespace hopsweep::dds {

// A DDS entity that cannot be made; the message says which.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A DDS setting the user can fix: the profile file, the domain id, the identity folder.
class DdsConfigError : public UserError {
 public:
  using UserError::UserError;
};

}  // namespace hopsweep::dds
