#include "client/certs/pki.h"

#include <cstdio>
#include <openssl/err.h>
#include <openssl/pem.h>

#include "client/certs/certs_error.h"
#include "idl/identity.h"

namespace hopsweep::certs {
namespace {

constexpr std::time_t kDay = 24 * 60 * 60;
constexpr int kSerialBits = 127;  // random serials, positive in DER (RFC 5280: at most 20 octets)

// Every OpenSSL failure becomes one error naming the step and OpenSSL's own reason.
void Check(bool ok, const char* step) {
  if (ok) return;
  char reason[256] = "unknown reason";
  if (unsigned long code = ERR_get_error(); code != 0) ERR_error_string_n(code, reason, sizeof reason);
  ERR_clear_error();
  throw CertsError(std::string("OpenSSL could not ") + step + ": " + reason);
}

void AddName(X509_NAME* name, const char* field, const std::string& value) {
  Check(X509_NAME_add_entry_by_txt(name, field, MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(value.c_str()),
                                   -1, -1, 0) == 1,
        "set a certificate subject");
}

void AddExtension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX context;
  X509V3_set_ctx_nodb(&context);
  X509V3_set_ctx(&context, issuer, cert, nullptr, nullptr, 0);
  ssl::Extension extension(X509V3_EXT_conf_nid(nullptr, &context, nid, value));
  Check(extension != nullptr && X509_add_ext(cert, extension.get(), -1) == 1, "add a certificate extension");
}

// Everything a certificate has but its subject's fields, its issuer and its extensions.
ssl::Cert NewCert(EVP_PKEY* key, const Validity& validity) {
  ssl::Cert cert(X509_new());
  Check(cert != nullptr && X509_set_version(cert.get(), 2) == 1, "create a certificate");
  ssl::Bignum serial(BN_new());
  Check(serial != nullptr && BN_rand(serial.get(), kSerialBits, BN_RAND_TOP_ANY, BN_RAND_BOTTOM_ANY) == 1 &&
            BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(cert.get())) != nullptr,
        "make a serial number");
  Check(ASN1_TIME_set(X509_getm_notBefore(cert.get()), validity.not_before) != nullptr &&
            ASN1_TIME_set(X509_getm_notAfter(cert.get()), validity.not_after) != nullptr,
        "set a validity window");
  Check(X509_set_pubkey(cert.get(), key) == 1, "set a public key");
  return cert;
}

ssl::Bio MemoryBio() {
  ssl::Bio bio(BIO_new(BIO_s_mem()));
  Check(bio != nullptr, "allocate a buffer");
  return bio;
}

ssl::Bio FileBio(const std::string& path) {
  ssl::Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) throw CertsError("cannot read " + path);
  return bio;
}

}  // namespace

Validity ValidityFrom(std::time_t now, int days) { return {now - kDay, now + days * kDay}; }

ssl::Key NewKey() {
  ssl::Key key(EVP_EC_gen("P-256"));
  Check(key != nullptr, "generate a P-256 key");
  return key;
}

ssl::Cert NewCaCert(EVP_PKEY* key, const std::string& common_name, const Validity& validity) {
  ssl::Cert cert = NewCert(key, validity);
  X509_NAME* name = X509_get_subject_name(cert.get());
  AddName(name, "O", dds::kSubjectOrganisation);
  AddName(name, "CN", common_name);
  Check(X509_set_issuer_name(cert.get(), name) == 1, "set a certificate issuer");
  AddExtension(cert.get(), cert.get(), NID_basic_constraints, "critical,CA:TRUE");
  // digitalSignature too: the permissions CA signs the governance and permissions documents
  // itself, and S/MIME verification requires it of the signer.
  AddExtension(cert.get(), cert.get(), NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  AddExtension(cert.get(), cert.get(), NID_subject_key_identifier, "hash");
  Check(X509_sign(cert.get(), key, EVP_sha256()) > 0, "sign a CA certificate");
  return cert;
}

ssl::Cert NewIdentityCert(EVP_PKEY* key, const std::string& name, protocol::Role role, X509* ca_cert,
                          EVP_PKEY* ca_key, const Validity& validity) {
  ssl::Cert cert = NewCert(key, validity);
  // Added most general first, so RFC 2253 (last first) prints CN=<name>,OU=<role>,O=hopsweep.
  X509_NAME* subject = X509_get_subject_name(cert.get());
  AddName(subject, "O", dds::kSubjectOrganisation);
  AddName(subject, "OU", std::string(protocol::Name(role)));
  AddName(subject, "CN", name);
  Check(X509_set_issuer_name(cert.get(), X509_get_subject_name(ca_cert)) == 1, "set a certificate issuer");
  AddExtension(cert.get(), ca_cert, NID_basic_constraints, "critical,CA:FALSE");
  AddExtension(cert.get(), ca_cert, NID_key_usage, "critical,digitalSignature,keyAgreement");
  AddExtension(cert.get(), ca_cert, NID_subject_key_identifier, "hash");
  AddExtension(cert.get(), ca_cert, NID_authority_key_identifier, "keyid:always");
  Check(X509_sign(cert.get(), ca_key, EVP_sha256()) > 0, "sign a certificate");
  return cert;
}

std::string CertPem(X509* cert) {
  ssl::Bio out = MemoryBio();
  Check(PEM_write_bio_X509(out.get(), cert) == 1, "write a certificate");
  return ssl::Contents(out.get());
}

std::string KeyPem(EVP_PKEY* key) {
  ssl::Bio out = MemoryBio();
  Check(PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) == 1, "write a key");
  return ssl::Contents(out.get());
}

ssl::Cert ReadCert(const std::string& path) {
  ssl::Bio in = FileBio(path);
  ssl::Cert cert(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!cert) throw CertsError(path + " is not a PEM certificate");
  return cert;
}

ssl::Key ReadKey(const std::string& path) {
  ssl::Bio in = FileBio(path);
  ssl::Key key(PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr));
  if (!key) throw CertsError(path + " is not an unencrypted PEM private key");
  return key;
}

std::string SignDocument(const std::string& text, X509* signer, EVP_PKEY* key) {
  constexpr int kFlags = PKCS7_DETACHED | PKCS7_TEXT;
  // Read once to sign and once more to write the clear text beside the signature.
  ssl::Bio to_sign(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  ssl::Bio to_write(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  Check(to_sign != nullptr && to_write != nullptr, "allocate a buffer");
  ssl::Pkcs7 signature(PKCS7_sign(signer, key, nullptr, to_sign.get(), kFlags));
  Check(signature != nullptr, "sign a document");
  ssl::Bio out = MemoryBio();
  Check(SMIME_write_PKCS7(out.get(), signature.get(), to_write.get(), kFlags) == 1, "write a signed document");
  return ssl::Contents(out.get());
}

}  // namespace hopsweep::certs
