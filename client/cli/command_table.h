#pragma once

#include <span>
#include <string_view>

// The programs behind `hopsweep`. The user has one command; behind it each program loads only
// what its commands need (docs/architecture.md, "Programs"): the front end the science core,
// the others Fast DDS, or SQLite with SuiteSparse and PLplot. A program hands a command it does
// not run to the program that does (runner.cc); the command table (commands/command_table.inc)
// says which program runs each command.

namespace hopsweep::client {

enum class Program {
  kHopsweep,  // hopsweep: sample, optimum, curve, plan, --help (science core and specs only)
  kSweeps,    // hopsweep-sweeps: the coordinator's commands and `run` (Fast DDS)
  kAnalysis,  // hopsweep-analysis: stored sweeps' optima, errors, fits and figures
  kServe,     // hopsweep-serve: the web dashboard
  kResults,   // hopsweep-results: a results database read directly (query --db, list --db, export)
};

// The program's file name, "hopsweep", "hopsweep-sweeps", ...
std::string_view ProgramName(Program program);

}  // namespace hopsweep::client
