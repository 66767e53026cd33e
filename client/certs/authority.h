#pragma once

#include <string>

#include "core/protocol/roles.h"

// A CA folder, made by `hopsweep certs init DIR`:
//   identity_ca.pem, identity_ca.key        the identity CA: signs participants' certificates
//   permissions_ca.pem, permissions_ca.key  the permissions CA: signs governance and permissions
//   governance.p7s                          the domain's signed governance, the same for all
// and one identity folder (idl/identity.h) per `hopsweep certs issue DIR --role R --name N`,
// at DIR/N. Keys are written readable by their owner only; the CA keys never leave DIR.

namespace hopsweep::certs {

inline constexpr int kCaDays = 3650;        // the CAs: ten years
inline constexpr int kIdentityDays = 365;   // an identity's certificate and permissions: a year
inline constexpr int kMaxIdentityDays = 3650;

// Refuses a folder that already holds a CA (never overwrites one).
void InitAuthority(const std::string& dir, int days = kCaDays);

struct IssueOptions {
  int days = kIdentityDays;  // validity from one day before now, in [1, kMaxIdentityDays]
  bool replace = false;      // re-issue an existing identity (a new key): rotation
};

// Returns the identity folder's path. Refuses an existing one unless options.replace.
std::string IssueIdentity(const std::string& dir, protocol::Role role, const std::string& name,
                          const IssueOptions& options = {});

}  // namespace hopsweep::certs
