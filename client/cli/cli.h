#pragma once

#include <iosfwd>

// The `hopsweep` command line with every command in this one process (tests, and programs that
// link everything): parses argv, runs one subcommand, maps errors to exit codes. Exit codes:
// 0 success; 2 bad input (one line on `err` naming field, value and range); 3 the computation
// finished but found no result (e.g. no gait in the scan); 1 internal error.

namespace hopsweep::client {

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace hopsweep::client
