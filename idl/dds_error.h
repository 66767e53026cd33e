#pragma once

#include <stdexcept>

namespace hopsweep::dds {

// A DDS entity, profile or identity that cannot be made or read; the message says which.
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hopsweep::dds
