#pragma once

#include <string>
#include <vector>

// Revocation of identities issued by a CA folder (`hopsweep certs revoke DIR --name N`): the
// identity CA's certificate revocation list, DIR/identity_ca.crl, signed by the identity CA and
// copied into every identity folder under DIR, where every program reads it beside its identity
// (idl/identity.h, kCrlFile) and refuses to authenticate a peer whose certificate it lists.

namespace hopsweep::certs {

struct Revocation {
  std::string crl_path;                        // DIR/identity_ca.crl
  std::vector<std::string> revoked_serials;    // every serial the CRL now lists, hex
  std::vector<std::string> updated_folders;    // identity folders under DIR that got the new CRL
};

// Adds DIR/NAME's certificate to the CRL (kept: earlier revocations stay listed) and re-signs it;
// the CRL is valid until the identity CA itself expires, so it never lapses while the CA is in
// use (an expired CRL would make every peer fail authentication). The identity folder itself is
// kept (its owner may still need to know what it was); its certificate is refused from now on.
// Throws CertsError for a folder that is not a CA, an unknown identity, or one of another CA.
Revocation RevokeIdentity(const std::string& dir, const std::string& name);

// The serials (hex) a PEM CRL lists; for tests and `certs revoke`'s message.
std::vector<std::string> RevokedSerials(const std::string& crl_path);

}  // namespace hopsweep::certs
