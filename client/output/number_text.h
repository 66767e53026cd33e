#pragma once

#include <cstdio>
#include <string>

namespace hopsweep::client {

// One number through a printf format: NumberText("%.10g", 0.57) is "0.57".
inline std::string NumberText(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace hopsweep::client
