#include "client/certs/revocation.h"

#include <openssl/pem.h>
#include <openssl/x509.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>

#include "client/certs/certs_error.h"
#include "client/certs/pki.h"
#include "idl/identity.h"

namespace hopsweep::certs {
namespace {

namespace fs = std::filesystem;

using Crl = std::unique_ptr<X509_CRL, ssl::Freer<X509_CRL_free>>;
using Revoked = std::unique_ptr<X509_REVOKED, ssl::Freer<X509_REVOKED_free>>;
using Time = std::unique_ptr<ASN1_TIME, ssl::Freer<ASN1_TIME_free>>;

constexpr const char* kIdentityCaKey = "identity_ca.key";

void Check(bool ok, const char* what) {
  if (!ok) throw CertsError(std::string("OpenSSL could not ") + what);
}

Crl ReadCrl(const fs::path& path) {
  ssl::Bio in(BIO_new_file(path.c_str(), "r"));
  if (!in) return nullptr;
  Crl crl(PEM_read_bio_X509_CRL(in.get(), nullptr, nullptr, nullptr));
  if (!crl) throw CertsError(path.string() + " is not a PEM certificate revocation list");
  return crl;
}

std::string Hex(const ASN1_INTEGER* serial) {
  ssl::Bignum bn(ASN1_INTEGER_to_BN(serial, nullptr));
  Check(bn != nullptr, "read a serial number");
  char* hex = BN_bn2hex(bn.get());
  Check(hex != nullptr, "print a serial number");
  std::string text(hex);
  OPENSSL_free(hex);
  return text;
}

void AddRevoked(X509_CRL* crl, const ASN1_INTEGER* serial, const ASN1_TIME* when) {
  Revoked entry(X509_REVOKED_new());
  Check(entry != nullptr && X509_REVOKED_set_serialNumber(entry.get(), const_cast<ASN1_INTEGER*>(serial)) == 1 &&
            X509_REVOKED_set_revocationDate(entry.get(), const_cast<ASN1_TIME*>(when)) == 1,
        "make a revocation entry");
  Check(X509_CRL_add0_revoked(crl, entry.get()) == 1, "add a revocation entry");
  entry.release();  // owned by the CRL now
}

// Written beside and renamed into place: a reader never sees half a CRL.
void WritePem(const fs::path& path, X509_CRL* crl) {
  const fs::path temp = path.string() + ".new";
  {
    ssl::Bio out(BIO_new_file(temp.c_str(), "w"));
    if (!out || PEM_write_bio_X509_CRL(out.get(), crl) != 1) {
      throw CertsError("cannot write " + temp.string());
    }
  }
  std::error_code error;
  fs::rename(temp, path, error);
  if (error) throw CertsError("cannot replace " + path.string() + ": " + error.message());
}

}  // namespace

std::vector<std::string> RevokedSerials(const std::string& crl_path) {
  std::vector<std::string> serials;
  Crl crl = ReadCrl(crl_path);
  if (!crl) throw CertsError("cannot read " + crl_path);
  STACK_OF(X509_REVOKED)* entries = X509_CRL_get_REVOKED(crl.get());
  for (int i = 0; i < sk_X509_REVOKED_num(entries); ++i) {
    serials.push_back(Hex(X509_REVOKED_get0_serialNumber(sk_X509_REVOKED_value(entries, i))));
  }
  return serials;
}

Revocation RevokeIdentity(const std::string& dir_text, const std::string& name) {
  const fs::path dir(dir_text);
  if (!dds::ValidIdentityName(name)) throw CertsError("no identity named '" + name + "' can exist (see certs issue)");
  ssl::Cert ca = ReadCert((dir / dds::kIdentityCaFile).string());
  ssl::Key ca_key = ReadKey((dir / kIdentityCaKey).string());
  const fs::path cert_path = dir / name / dds::kCertFile;
  if (!fs::exists(cert_path)) throw CertsError("no identity " + name + " in " + dir.string() + " (no " + cert_path.string() + ")");
  ssl::Cert victim = ReadCert(cert_path.string());
  if (X509_check_issued(ca.get(), victim.get()) != X509_V_OK) {
    throw CertsError(cert_path.string() + " was not issued by the identity CA of " + dir.string());
  }

  const fs::path crl_path = dir / dds::kCrlFile;
  Crl old = ReadCrl(crl_path);
  Crl crl(X509_CRL_new());
  Time now(ASN1_TIME_set(nullptr, std::time(nullptr)));
  Check(crl != nullptr && now != nullptr && X509_CRL_set_version(crl.get(), 1) == 1 &&
            X509_CRL_set_issuer_name(crl.get(), X509_get_subject_name(ca.get())) == 1 &&
            X509_CRL_set1_lastUpdate(crl.get(), now.get()) == 1 &&
            X509_CRL_set1_nextUpdate(crl.get(), X509_get0_notAfter(ca.get())) == 1,
        "start a revocation list");
  const ASN1_INTEGER* serial = X509_get0_serialNumber(victim.get());
  bool listed = false;
  if (old) {
    STACK_OF(X509_REVOKED)* entries = X509_CRL_get_REVOKED(old.get());
    for (int i = 0; i < sk_X509_REVOKED_num(entries); ++i) {
      const X509_REVOKED* entry = sk_X509_REVOKED_value(entries, i);
      listed |= ASN1_INTEGER_cmp(X509_REVOKED_get0_serialNumber(entry), serial) == 0;
      AddRevoked(crl.get(), X509_REVOKED_get0_serialNumber(entry), X509_REVOKED_get0_revocationDate(entry));
    }
  }
  if (!listed) AddRevoked(crl.get(), serial, now.get());
  Check(X509_CRL_sort(crl.get()) == 1 && X509_CRL_sign(crl.get(), ca_key.get(), EVP_sha256()) > 0,
        "sign the revocation list");
  WritePem(crl_path, crl.get());

  Revocation result;
  result.crl_path = crl_path.string();
  result.revoked_serials = RevokedSerials(result.crl_path);
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (!entry.is_directory() || !fs::exists(entry.path() / dds::kCertFile)) continue;
    WritePem(entry.path() / dds::kCrlFile, crl.get());
    result.updated_folders.push_back(entry.path().string());
  }
  std::sort(result.updated_folders.begin(), result.updated_folders.end());
  return result;
}

}  // namespace hopsweep::certs
