#pragma once

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

// `hopsweep certs init DIR` and `hopsweep certs issue DIR --role ROLE --name NAME`
// (client/certs/authority.h).

namespace hopsweep::certs {

struct CertsCommand {
  std::string dir;
  std::string role;
  std::string name;
  int days = 0;  // 0: the default of each command
  bool replace = false;
  CLI::App* init = nullptr;
  CLI::App* issue = nullptr;

  bool parsed() const;
};

// Adds `certs` and its two subcommands to the hopsweep command line.
void AddCertsCommands(CLI::App& app, CertsCommand& command);
int RunCerts(const CertsCommand& command, std::ostream& out);

}  // namespace hopsweep::certs
