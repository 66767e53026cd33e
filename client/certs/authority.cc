#include "client/certs/authority.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include "client/certs/certs_error.h"
#include "client/certs/documents.h"
#include "client/certs/pki.h"
#include "core/model/validation_error.h"
#include "idl/identity.h"

namespace hopsweep::certs {
namespace {

namespace fs = std::filesystem;

constexpr const char* kIdentityCaKey = "identity_ca.key";
constexpr const char* kPermissionsCaKey = "permissions_ca.key";

// Created, never overwritten, with `mode` from the start (a key is never readable by others,
// not even for a moment).
void WriteNew(const fs::path& path, const std::string& content, mode_t mode) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) throw CertsError("cannot create " + path.string() + ": " + std::strerror(errno));
  const bool ok = write(fd, content.data(), content.size()) == static_cast<ssize_t>(content.size());
  const bool closed = close(fd) == 0;
  if (!ok || !closed) throw CertsError("cannot write " + path.string());
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw CertsError("cannot read " + path.string() + " (is this a folder made by hopsweep certs init?)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void CheckDays(int days) {
  if (days < 1 || days > kMaxIdentityDays) {
    throw model::ValidationError("days", days,
                                 "a whole number of days in [1, " + std::to_string(kMaxIdentityDays) + "]");
  }
}

// A fresh private folder beside `final_path`, renamed into place once complete.
fs::path TempFolderBeside(const fs::path& final_path) {
  std::string pattern = (final_path.parent_path() / ("." + final_path.filename().string() + ".XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw CertsError("cannot create a folder in " + final_path.parent_path().string());
  }
  return pattern;
}

void WriteIdentity(const fs::path& dir, const fs::path& out, protocol::Role role, const std::string& name,
                   const Validity& validity) {
  const ssl::Cert identity_ca = ReadCert(dir / dds::kIdentityCaFile);
  const ssl::Key identity_ca_key = ReadKey(dir / kIdentityCaKey);
  const ssl::Cert permissions_ca = ReadCert(dir / dds::kPermissionsCaFile);
  const ssl::Key permissions_ca_key = ReadKey(dir / kPermissionsCaKey);
  const ssl::Key key = NewKey();
  const ssl::Cert cert = NewIdentityCert(key.get(), name, role, identity_ca.get(), identity_ca_key.get(), validity);
  const dds::PeerIdentity identity{dds::SubjectFor(name, role), name, role};
  WriteNew(out / dds::kKeyFile, KeyPem(key.get()), 0600);
  WriteNew(out / dds::kCertFile, CertPem(cert.get()), 0644);
  WriteNew(out / dds::kIdentityCaFile, ReadText(dir / dds::kIdentityCaFile), 0644);
  WriteNew(out / dds::kPermissionsCaFile, ReadText(dir / dds::kPermissionsCaFile), 0644);
  WriteNew(out / dds::kGovernanceFile, ReadText(dir / dds::kGovernanceFile), 0644);
  WriteNew(out / dds::kPermissionsFile,
           SignDocument(PermissionsXml(identity, validity), permissions_ca.get(), permissions_ca_key.get()), 0644);
}

}  // namespace

void InitAuthority(const std::string& dir_text, int days) {
  const fs::path dir(dir_text);
  for (const char* file : {dds::kIdentityCaFile, kIdentityCaKey, dds::kPermissionsCaFile, kPermissionsCaKey,
                           dds::kGovernanceFile}) {
    if (fs::exists(dir / file)) {
      throw CertsError(dir_text + " already holds a CA (" + file + "); hopsweep never overwrites one");
    }
  }
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw CertsError("cannot create " + dir_text + ": " + error.message());
  fs::permissions(dir, fs::perms::owner_all, error);  // it holds the CAs' keys
  const Validity validity = ValidityFrom(std::time(nullptr), days);
  const ssl::Key identity_key = NewKey();
  const ssl::Cert identity_ca = NewCaCert(identity_key.get(), "hopsweep identity CA", validity);
  const ssl::Key permissions_key = NewKey();
  const ssl::Cert permissions_ca = NewCaCert(permissions_key.get(), "hopsweep permissions CA", validity);
  WriteNew(dir / kIdentityCaKey, KeyPem(identity_key.get()), 0600);
  WriteNew(dir / dds::kIdentityCaFile, CertPem(identity_ca.get()), 0644);
  WriteNew(dir / kPermissionsCaKey, KeyPem(permissions_key.get()), 0600);
  WriteNew(dir / dds::kPermissionsCaFile, CertPem(permissions_ca.get()), 0644);
  WriteNew(dir / dds::kGovernanceFile, SignDocument(GovernanceXml(), permissions_ca.get(), permissions_key.get()),
           0644);
}

std::string IssueIdentity(const std::string& dir_text, protocol::Role role, const std::string& name,
                          const IssueOptions& options) {
  if (!dds::ValidIdentityName(name)) {
    throw model::ValidationError("name", name, "1-64 characters of A-Z a-z 0-9 . _ -, starting with a letter or digit");
  }
  CheckDays(options.days);
  const fs::path dir(dir_text);
  const fs::path out = dir / name;
  if (fs::exists(out) && !options.replace) {
    throw CertsError(out.string() + " exists (re-issue it with --replace: a new key and certificate)");
  }
  // Built in a private folder and renamed into place, so a failure leaves no half identity and
  // a replaced one is swapped whole.
  const fs::path building = TempFolderBeside(out);
  try {
    WriteIdentity(dir, building, role, name, ValidityFrom(std::time(nullptr), options.days));
    if (fs::exists(out)) {
      const fs::path old = TempFolderBeside(out);
      fs::rename(out, old / name);
      fs::rename(building, out);
      fs::remove_all(old);
    } else {
      fs::rename(building, out);
    }
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(building, ignored);
    throw;
  }
  return out.string();
}

}  // namespace hopsweep::certs
