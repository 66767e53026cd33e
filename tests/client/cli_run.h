#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "client/cli/cli.h"

// One `hopsweep ARGS...` run in-process (client::RunCli, every command), for the client's tests.

namespace hopsweep::testing {

struct CliRun {
  int code;
  std::string out, err;
};

inline CliRun Hopsweep(std::vector<const char*> args) {
  args.insert(args.begin(), "hopsweep");
  std::ostringstream out, err;
  const int code = client::RunCli(static_cast<int>(args.size()), args.data(), out, err);
  return {code, out.str(), err.str()};
}

}  // namespace hopsweep::testing
