#pragma once

#include <ctime>
#include <string>

#include "core/protocol/roles.h"
#include "idl/ssl_handles.h"

// Keys, certificates and signed documents for hopsweep's identities, made with OpenSSL's
// library (no cryptography of our own): P-256 keys, X.509 v3 certificates signed with
// ECDSA-SHA256, and S/MIME clear-signed documents as Fast DDS's Access-Permissions plugin reads
// them (PKCS7_verify with PKCS7_TEXT, like `openssl smime -sign -text`).

namespace hopsweep::certs {

// A validity window, seconds since the epoch (UTC).
struct Validity {
  std::time_t not_before = 0;
  std::time_t not_after = 0;
};

// From one day before `now` (Fast DDS reads the permissions' times as local time, so a day
// covers any time zone, and a little clock skew between hosts) until `days` after it.
Validity ValidityFrom(std::time_t now, int days);

ssl::Key NewKey();
// A self-signed CA certificate, subject CN=<common_name>,O=hopsweep.
ssl::Cert NewCaCert(EVP_PKEY* key, const std::string& common_name, const Validity& validity);
// A participant's certificate for CN=<name>,OU=<role>,O=hopsweep, signed by the CA.
ssl::Cert NewIdentityCert(EVP_PKEY* key, const std::string& name, protocol::Role role, X509* ca_cert,
                          EVP_PKEY* ca_key, const Validity& validity);

std::string CertPem(X509* cert);
std::string KeyPem(EVP_PKEY* key);
// Throw CertsError naming the file.
ssl::Cert ReadCert(const std::string& path);
ssl::Key ReadKey(const std::string& path);

// `text` signed by `signer` as S/MIME (multipart/signed, the text in clear).
std::string SignDocument(const std::string& text, X509* signer, EVP_PKEY* key);

}  // namespace hopsweep::certs
