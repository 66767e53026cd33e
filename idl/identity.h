#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/protocol/roles.h"

// Who a participant is on a secured hopsweep domain (docs/security.md).
//
// An identity folder, made by `hopsweep certs issue DIR --role ROLE --name NAME`, holds:
//   cert.pem            the participant's certificate, signed by the identity CA
//   key.pem             its private key (P-256), readable by its owner only
//   identity_ca.pem     the identity CA's certificate: whom to believe in authentication
//   permissions_ca.pem  the permissions CA's certificate: who signs governance and permissions
//   governance.p7s      the domain's rules (signed): no unauthenticated participants,
//                       discovery, liveliness, RTPS messages and data encrypted
//   permissions.p7s     what this subject may publish and subscribe (signed)
//   identity_ca.crl     optional: the identity CA's revocation list (`hopsweep certs revoke`);
//                       when present, a peer whose certificate it lists is not authenticated
// Every certificate subject has one layout, in RFC 2253 order:
//   CN=<name>,OU=<role>,O=hopsweep
// with <name> of 1-64 characters [A-Za-z0-9._-] (starting with a letter or digit) and <role>
// one of coordinator, worker, client, viewer, admin.

namespace hopsweep::dds {

inline constexpr const char* kCertFile = "cert.pem";
inline constexpr const char* kKeyFile = "key.pem";
inline constexpr const char* kIdentityCaFile = "identity_ca.pem";
inline constexpr const char* kPermissionsCaFile = "permissions_ca.pem";
inline constexpr const char* kGovernanceFile = "governance.p7s";
inline constexpr const char* kPermissionsFile = "permissions.p7s";
inline constexpr const char* kCrlFile = "identity_ca.crl";
inline constexpr const char* kSubjectOrganisation = "hopsweep";

struct PeerIdentity {
  std::string subject;  // CN=<name>,OU=<role>,O=hopsweep
  std::string name;
  protocol::Role role = protocol::Role::kViewer;

  bool operator==(const PeerIdentity&) const = default;
};

bool ValidIdentityName(std::string_view name);
std::string SubjectFor(std::string_view name, protocol::Role role);
// Unset when the subject is not of hopsweep's layout.
std::optional<PeerIdentity> ParseSubject(std::string_view subject);

// On a secured domain a worker is who its certificate says: the worker id it declares in its
// messages must be its identity's name, or begin with that name and a '/' (several processes of
// one identity, e.g. a Slurm array: "worker-b/node17-4242-1a2b"). The coordinator refuses any
// other (docs/security.md, "Workers are their certificates"); hopsweep-worker picks such an id.
bool WorkerIdBelongsTo(std::string_view worker_id, const PeerIdentity& identity);
// `worker_id` made one of `identity`'s: unchanged if it is, else prefixed with the name and '/'.
std::string WorkerIdFor(const std::string& worker_id, const PeerIdentity& identity);

// The identity a folder holds, from its certificate's subject. Throws DdsConfigError naming the
// folder and what is wrong: a missing file, a private key others may read, a certificate that
// does not parse or whose subject is not of hopsweep's layout.
PeerIdentity LoadIdentity(const std::string& folder);

}  // namespace hopsweep::dds
