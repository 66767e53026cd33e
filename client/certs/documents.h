#pragma once

#include <string>
#include <vector>

#include "client/certs/pki.h"
#include "idl/identity.h"

// The two XML documents of DDS-Security's access control, as hopsweep writes them (each is then
// signed by the permissions CA):
// - governance, one per domain set: unauthenticated participants are refused; joining needs
//   valid permissions; discovery, liveliness, whole RTPS messages and every topic's
//   submessages and data are encrypted (AES-GCM);
// - permissions, one per identity: its subject may publish its role's topics in one partition,
//   its own subject (idl/writer_identities.h), and subscribe to its role's topics in any.

namespace hopsweep::certs {

struct RoleTopics {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

// Exactly what docs/security.md's table of roles says.
RoleTopics TopicsOf(protocol::Role role);

std::string GovernanceXml();
std::string PermissionsXml(const dds::PeerIdentity& identity, const Validity& validity);

}  // namespace hopsweep::certs
