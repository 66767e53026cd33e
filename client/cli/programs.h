#pragma once

#include <string>

// Finding and starting hopsweep's sibling programs (the workers `run` spawns, the programs behind
// the `hopsweep` front end).

namespace hopsweep::client {

// Path of a sibling program: $HOPSWEEP_<NAME>_BIN (NAME the part after "hopsweep-", upper case),
// next to this executable, the build tree's layout (../worker/, ../coordinator/, ../client/),
// the install layout (bin/ beside libexec/hopsweep/), else the name itself (found on PATH).
std::string FindProgram(const std::string& name);

// Replaces this process with the program `name` (FindProgram), given the same argv; returns only
// when it cannot be started, with the reason.
std::string ExecProgram(const std::string& name, int argc, const char* const* argv);

}  // namespace hopsweep::client
