#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>

#include "client/certs/authority.h"
#include "client/certs/revocation.h"
#include "client/commands/sweep_commands.h"
#include "core/model/validation_error.h"

// hopsweep certs: the CAs and identity folders of a secured domain (client/certs/authority.h,
// docs/security.md).

namespace hopsweep::client {

namespace {

// `hopsweep certs init DIR`, `hopsweep certs issue DIR --role ROLE --name NAME` and
// `hopsweep certs revoke DIR --name NAME`.
struct CertsCommand {
  std::string dir;
  std::string role;
  std::string name;
  int days = 0;  // 0: the default of each command
  bool replace = false;
  CLI::App* init = nullptr;
  CLI::App* revoke = nullptr;
};

int RunCerts(const CertsCommand& c, std::ostream& out) {
  if (c.init->parsed()) {
    if (c.days < 0 || c.days > certs::kCaDays) {
      throw model::ValidationError("days", c.days, "a whole number of days in [1, " + std::to_string(certs::kCaDays) + "]");
    }
    certs::InitAuthority(c.dir, c.days > 0 ? c.days : certs::kCaDays);
    out << "CA folder " << c.dir << ": identity CA, permissions CA and governance made\n"
        << "next: hopsweep certs issue " << c.dir << " --role coordinator --name NAME\n";
    return 0;
  }
  if (c.revoke->parsed()) {
    const certs::Revocation r = certs::RevokeIdentity(c.dir, c.name);
    out << "revoked " << c.name << ": " << r.crl_path << " lists " << r.revoked_serials.size()
        << " certificate(s); copied into " << r.updated_folders.size() << " identity folder(s) under " << c.dir
        << "\ncopy " << r.crl_path << " into every identity folder kept elsewhere (as identity_ca.crl) and restart "
        << "its program: a program refuses the revoked identity once it has the new list\n";
    return 0;
  }
  const std::optional<protocol::Role> role = protocol::ParseRole(c.role);
  if (!role) throw model::ValidationError("role", c.role, "coordinator, worker, client, viewer or admin");
  const std::string folder =
      certs::IssueIdentity(c.dir, *role, c.name, {c.days != 0 ? c.days : certs::kIdentityDays, c.replace});
  out << "identity " << folder << ": CN=" << c.name << ",OU=" << c.role << "\n"
      << "use it with --identity " << folder << " (or HOPSWEEP_IDENTITY=" << folder << ")\n";
  return 0;
}

}  // namespace

Registered AddCerts(CLI::App& certs) {
  auto c = std::make_shared<CertsCommand>();
  certs.require_subcommand(1);
  c->init = certs.add_subcommand("init", "Create an identity CA, a permissions CA and the signed governance in DIR");
  c->init->add_option("dir", c->dir, "CA folder (created; an existing CA is never overwritten)")->required();
  c->init->add_option("--days", c->days, "CA validity in days (default 3650)");
  CLI::App* issue =
      certs.add_subcommand("issue", "Issue an identity folder DIR/NAME: key, certificate, signed permissions");
  issue->add_option("dir", c->dir, "CA folder made by hopsweep certs init")->required();
  issue->add_option("--role", c->role, "coordinator | worker | client | viewer | admin")->required();
  issue->add_option("--name", c->name, "the identity's name (its certificate's CN and its folder)")->required();
  issue->add_option("--days", c->days, "validity in days from one day before now (default 365)");
  issue->add_flag("--replace", c->replace, "re-issue an existing identity with a new key (rotation)");
  c->revoke = certs.add_subcommand(
      "revoke", "Revoke the identity DIR/NAME: add it to the identity CA's revocation list, DIR/identity_ca.crl");
  c->revoke->add_option("dir", c->dir, "CA folder made by hopsweep certs init")->required();
  c->revoke->add_option("--name", c->name, "the identity to revoke")->required();
  return Bind(c, RunCerts);
}

}  // namespace hopsweep::client
