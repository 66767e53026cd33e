#pragma once

#include <span>
#include <string_view>

// The one list of `hopsweep` commands: each command's name, its --help line, and the program
// that runs it. The user has one command, `hopsweep`; behind it each program loads only what its
// commands need (docs/architecture.md, "Programs"): the front end the science core, the others
// Fast DDS, or SQLite with SuiteSparse and PLplot. A program hands a command it does not run to
// the program that does (runner.cc), so the table decides where every command runs.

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

struct CommandInfo {
  std::string_view name;
  std::string_view description;  // the line --help shows
  Program program;
};

// Every command, in the order --help lists them.
std::span<const CommandInfo> Commands();

// The command named `name`, or nullptr.
const CommandInfo* FindCommand(std::string_view name);

}  // namespace hopsweep::client
