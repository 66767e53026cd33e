#include "client/certs/certs_command.h"

#include <CLI/CLI.hpp>
#include <ostream>

#include "client/certs/authority.h"
#include "core/model/validation_error.h"

namespace hopsweep::certs {

bool CertsCommand::parsed() const { return (init && init->parsed()) || (issue && issue->parsed()); }

void AddCertsCommands(CLI::App& app, CertsCommand& c) {
  CLI::App* certs = app.add_subcommand("certs", "Make the CAs and identities of a secured domain (docs/security.md)");
  certs->require_subcommand(1);
  c.init = certs->add_subcommand("init", "Create an identity CA, a permissions CA and the signed governance in DIR");
  c.init->add_option("dir", c.dir, "CA folder (created; an existing CA is never overwritten)")->required();
  c.init->add_option("--days", c.days, "CA validity in days (default 3650)");
  c.issue = certs->add_subcommand("issue", "Issue an identity folder DIR/NAME: key, certificate, signed permissions");
  c.issue->add_option("dir", c.dir, "CA folder made by hopsweep certs init")->required();
  c.issue->add_option("--role", c.role, "coordinator | worker | client | viewer | admin")->required();
  c.issue->add_option("--name", c.name, "the identity's name (its certificate's CN and its folder)")->required();
  c.issue->add_option("--days", c.days, "validity in days from one day before now (default 365)");
  c.issue->add_flag("--replace", c.replace, "re-issue an existing identity with a new key (rotation)");
}

int RunCerts(const CertsCommand& c, std::ostream& out) {
  if (c.init->parsed()) {
    if (c.days < 0 || c.days > kCaDays) {
      throw model::ValidationError("days", c.days, "a whole number of days in [1, " + std::to_string(kCaDays) + "]");
    }
    InitAuthority(c.dir, c.days > 0 ? c.days : kCaDays);
    out << "CA folder " << c.dir << ": identity CA, permissions CA and governance made\n"
        << "next: hopsweep certs issue " << c.dir << " --role coordinator --name NAME\n";
    return 0;
  }
  const std::optional<protocol::Role> role = protocol::ParseRole(c.role);
  if (!role) throw model::ValidationError("role", c.role, "coordinator, worker, client, viewer or admin");
  const std::string folder =
      IssueIdentity(c.dir, *role, c.name, {c.days != 0 ? c.days : kIdentityDays, c.replace});
  out << "identity " << folder << ": CN=" << c.name << ",OU=" << c.role << "\n"
      << "use it with --identity " << folder << " (or HOPSWEEP_IDENTITY=" << folder << ")\n";
  return 0;
}

}  // namespace hopsweep::certs
