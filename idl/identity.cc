#include "idl/identity.h"

#include <cstdio>
#include <filesystem>
#include <openssl/pem.h>
#include <sys/stat.h>

#include "idl/dds_error.h"
#include "idl/ssl_handles.h"

namespace hopsweep::dds {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxNameLength = 64;

bool NameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

// The subject as RFC 2253 prints it (last RDN first), as Fast DDS matches it to the grant.
std::string Rfc2253Subject(X509* cert) {
  ssl::Bio out(BIO_new(BIO_s_mem()));
  if (!out || X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253) < 0) {
    throw DdsError("cannot print a certificate subject");
  }
  return ssl::Contents(out.get());
}

}  // namespace

bool ValidIdentityName(std::string_view name) {
  if (name.empty() || name.size() > kMaxNameLength || name[0] == '.' || name[0] == '-' || name[0] == '_') {
    return false;
  }
  for (char c : name) {
    if (!NameChar(c)) return false;
  }
  return true;
}

std::string SubjectFor(std::string_view name, protocol::Role role) {
  return "CN=" + std::string(name) + ",OU=" + std::string(protocol::Name(role)) + ",O=" + kSubjectOrganisation;
}

std::optional<PeerIdentity> ParseSubject(std::string_view subject) {
  constexpr std::string_view kCn = "CN=";
  const std::string tail = std::string(",O=") + kSubjectOrganisation;
  if (subject.substr(0, kCn.size()) != kCn || subject.size() < kCn.size() + tail.size() ||
      subject.substr(subject.size() - tail.size()) != tail) {
    return std::nullopt;
  }
  const std::string_view middle = subject.substr(kCn.size(), subject.size() - kCn.size() - tail.size());
  const std::size_t ou = middle.find(",OU=");
  if (ou == std::string_view::npos) return std::nullopt;
  const std::string_view name = middle.substr(0, ou);
  const std::optional<protocol::Role> role = protocol::ParseRole(middle.substr(ou + 4));
  if (!role || !ValidIdentityName(name)) return std::nullopt;
  return PeerIdentity{std::string(subject), std::string(name), *role};
}

PeerIdentity LoadIdentity(const std::string& folder) {
  for (const char* file : {kCertFile, kKeyFile, kIdentityCaFile, kPermissionsCaFile, kGovernanceFile,
                           kPermissionsFile}) {
    if (!fs::is_regular_file(fs::path(folder) / file)) {
      throw DdsConfigError("identity " + folder + " has no " + file +
                     " (make one with: hopsweep certs issue DIR --role ROLE --name NAME)");
    }
  }
  // As ssh does with its keys: a private key others can read is no longer this identity's alone.
  struct stat key_stat {};
  const std::string key = (fs::path(folder) / kKeyFile).string();
  if (stat(key.c_str(), &key_stat) != 0 || (key_stat.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    throw DdsConfigError("identity " + folder + ": " + key + " may be read by others (run: chmod 600 " + key + ")");
  }
  const std::string cert_path = (fs::path(folder) / kCertFile).string();
  std::FILE* file = std::fopen(cert_path.c_str(), "r");
  if (file == nullptr) throw DdsConfigError("cannot read " + cert_path);
  ssl::Cert cert(PEM_read_X509(file, nullptr, nullptr, nullptr));
  std::fclose(file);
  if (!cert) throw DdsConfigError(cert_path + " is not a PEM certificate");
  const std::string subject = Rfc2253Subject(cert.get());
  std::optional<PeerIdentity> identity = ParseSubject(subject);
  if (!identity) {
    throw DdsConfigError(cert_path + " has subject '" + subject + "', not one of hopsweep's (CN=<name>,OU=<role>,O=" +
                   kSubjectOrganisation + ")");
  }
  return *identity;
}

bool WorkerIdBelongsTo(std::string_view worker_id, const PeerIdentity& identity) {
  const std::string_view name = identity.name;
  if (name.empty() || !worker_id.starts_with(name)) return false;
  return worker_id.size() == name.size() || worker_id[name.size()] == '/';
}

std::string WorkerIdFor(const std::string& worker_id, const PeerIdentity& identity) {
  return WorkerIdBelongsTo(worker_id, identity) ? worker_id : identity.name + "/" + worker_id;
}

}  // namespace hopsweep::dds
