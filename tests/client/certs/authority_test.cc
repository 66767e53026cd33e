#include "client/certs/authority.h"

#include <gtest/gtest.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <openssl/pem.h>
#include <sstream>
#include <sys/stat.h>

#include "client/certs/certs_error.h"
#include "client/certs/pki.h"
#include "client/certs/throwaway.h"
#include "core/model/validation_error.h"
#include "idl/dds_error.h"
#include "idl/identity.h"
#include "tests/scratch_dir.h"

// `hopsweep certs`: the folders it makes hold what Fast DDS's builtin plugins read, checked the
// way they check it (X509_verify_cert against the identity CA; SMIME_read_PKCS7 then
// PKCS7_verify with PKCS7_TEXT against the permissions CA), with the subject, roles, partitions
// and validity docs/security.md promises, and it never overwrites a CA or an identity unasked.

namespace hopsweep::certs {
namespace {

namespace fs = std::filesystem;
using protocol::Role;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

ssl::Store StoreOf(const fs::path& ca) {
  ssl::Store store(X509_STORE_new());
  ssl::Cert cert = ReadCert(ca);
  X509_STORE_add_cert(store.get(), cert.get());
  return store;
}

// The signed document's text, as Fast DDS's Access-Permissions plugin verifies it; empty when
// the signature does not verify against `ca`.
std::string VerifiedText(const fs::path& document, const fs::path& ca) {
  const std::string signed_text = Read(document);
  ssl::Bio in(BIO_new_mem_buf(signed_text.data(), static_cast<int>(signed_text.size())));
  BIO* content = nullptr;
  ssl::Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  ssl::Bio content_owner(content);
  if (!p7) return "";
  ssl::Store store = StoreOf(ca);
  ssl::Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) return "";
  std::string text = ssl::Contents(out.get());
  std::erase(text, '\r');  // S/MIME signs text with CRLF line ends
  return text;
}

bool CertVerifies(const fs::path& cert_path, const fs::path& ca) {
  ssl::Store store = StoreOf(ca);
  ssl::Cert cert = ReadCert(cert_path);
  X509_STORE_CTX* context = X509_STORE_CTX_new();
  X509_STORE_CTX_init(context, store.get(), cert.get(), nullptr);
  const bool ok = X509_verify_cert(context) == 1;
  X509_STORE_CTX_free(context);
  return ok;
}

mode_t Mode(const fs::path& path) {
  struct stat s {};
  stat(path.c_str(), &s);
  return s.st_mode & 0777;
}

TEST(Certs, AnIssuedIdentityIsWhatFastDdsChecks) {
  testing::ScratchDir scratch;
  const fs::path ca = fs::path(scratch.path()) / "ca";
  InitAuthority(ca);
  const fs::path folder = IssueIdentity(ca, Role::kWorker, "w1");
  EXPECT_EQ(folder, ca / "w1");
  EXPECT_EQ(dds::LoadIdentity(folder), (dds::PeerIdentity{"CN=w1,OU=worker,O=hopsweep", "w1", Role::kWorker}));
  EXPECT_EQ(Mode(folder / dds::kKeyFile), 0600u);
  EXPECT_EQ(Mode(ca / "identity_ca.key"), 0600u);
  EXPECT_EQ(Mode(ca / "permissions_ca.key"), 0600u);
  EXPECT_TRUE(CertVerifies(folder / dds::kCertFile, folder / dds::kIdentityCaFile));

  const std::string permissions = VerifiedText(folder / dds::kPermissionsFile, folder / dds::kPermissionsCaFile);
  ASSERT_FALSE(permissions.empty()) << "permissions do not verify";
  EXPECT_NE(permissions.find("<subject_name>CN=w1,OU=worker,O=hopsweep</subject_name>"), std::string::npos);
  // It publishes in its own subject's partition only, and reads every partition.
  EXPECT_NE(permissions.find("<topic>hopsweep_results</topic><topic>hopsweep_work_requests</topic></topics>\n"
                             "          <partitions><partition>CN=w1,OU=worker,O=hopsweep</partition>"),
            std::string::npos)
      << permissions;
  EXPECT_NE(permissions.find("<topic>hopsweep_assignments</topic><topic>hopsweep_progress</topic></topics>\n"
                             "          <partitions><partition>*</partition>"),
            std::string::npos);
  EXPECT_NE(permissions.find("<default>DENY</default>"), std::string::npos);

  const std::string governance = VerifiedText(folder / dds::kGovernanceFile, folder / dds::kPermissionsCaFile);
  ASSERT_FALSE(governance.empty()) << "governance does not verify";
  for (const char* rule : {"<allow_unauthenticated_participants>false<", "<enable_join_access_control>true<",
                           "<discovery_protection_kind>ENCRYPT<", "<liveliness_protection_kind>ENCRYPT<",
                           "<rtps_protection_kind>ENCRYPT<", "<data_protection_kind>ENCRYPT<"}) {
    EXPECT_NE(governance.find(rule), std::string::npos) << rule;
  }
}

TEST(Certs, AnotherCasSignaturesDoNotVerify) {
  testing::ScratchDir scratch;
  const fs::path ours = fs::path(scratch.path()) / "ours", theirs = fs::path(scratch.path()) / "theirs";
  InitAuthority(ours);
  InitAuthority(theirs);
  const fs::path folder = IssueIdentity(theirs, Role::kClient, "mallory");
  EXPECT_FALSE(CertVerifies(folder / dds::kCertFile, ours / dds::kIdentityCaFile));
  EXPECT_TRUE(VerifiedText(folder / dds::kPermissionsFile, ours / dds::kPermissionsCaFile).empty());
}

TEST(Certs, ValidityStartsADayBackAndLastsTheDaysAsked) {
  testing::ScratchDir scratch;
  const fs::path ca = fs::path(scratch.path()) / "ca";
  InitAuthority(ca);
  const std::time_t before = std::time(nullptr);
  const fs::path folder = IssueIdentity(ca, Role::kClient, "alice", {30, false});
  const std::time_t after = std::time(nullptr);
  ssl::Cert cert = ReadCert(folder / dds::kCertFile);
  constexpr std::time_t kDay = 86400;
  // ASN1_TIME_cmp_time_t: -1 when the certificate's time is before the given one.
  EXPECT_LE(ASN1_TIME_cmp_time_t(X509_get0_notBefore(cert.get()), after - kDay), 0);
  EXPECT_GE(ASN1_TIME_cmp_time_t(X509_get0_notBefore(cert.get()), before - kDay), 0);
  EXPECT_GE(ASN1_TIME_cmp_time_t(X509_get0_notAfter(cert.get()), before + 30 * kDay), 0);
  EXPECT_LE(ASN1_TIME_cmp_time_t(X509_get0_notAfter(cert.get()), after + 30 * kDay), 0);
  const std::string permissions = VerifiedText(folder / dds::kPermissionsFile, folder / dds::kPermissionsCaFile);
  char expected[32];
  const std::time_t not_after = before + 30 * kDay;
  std::strftime(expected, sizeof expected, "<not_after>%Y-%m-%d", std::gmtime(&not_after));
  EXPECT_NE(permissions.find(expected), std::string::npos) << permissions;
}

TEST(Certs, NothingIsOverwrittenUnasked) {
  testing::ScratchDir scratch;
  const fs::path ca = fs::path(scratch.path()) / "ca";
  InitAuthority(ca);
  const std::string ca_key = Read(ca / "identity_ca.key");
  EXPECT_THROW(InitAuthority(ca), CertsError);
  EXPECT_EQ(Read(ca / "identity_ca.key"), ca_key);
  const fs::path folder = IssueIdentity(ca, Role::kViewer, "val");
  const std::string key = Read(folder / dds::kKeyFile);
  EXPECT_THROW(IssueIdentity(ca, Role::kViewer, "val"), CertsError);
  EXPECT_EQ(Read(folder / dds::kKeyFile), key);
  // Rotation: a new key and certificate in the same folder, the old ones gone.
  IssueIdentity(ca, Role::kViewer, "val", {kIdentityDays, true});
  EXPECT_NE(Read(folder / dds::kKeyFile), key);
  EXPECT_EQ(dds::LoadIdentity(folder).role, Role::kViewer);
  for (const auto& entry : fs::directory_iterator(ca)) {
    EXPECT_NE(entry.path().filename().string()[0], '.') << "left behind: " << entry.path();
  }
}

TEST(Certs, BadNamesAndDaysNameTheField) {
  testing::ScratchDir scratch;
  const fs::path ca = fs::path(scratch.path()) / "ca";
  InitAuthority(ca);
  try {
    IssueIdentity(ca, Role::kWorker, "../escape");
    FAIL() << "a path as a name was accepted";
  } catch (const model::ValidationError& e) {
    EXPECT_EQ(e.field(), "name");
  }
  try {
    IssueIdentity(ca, Role::kWorker, "w1", {0, false});
    FAIL() << "0 days was accepted";
  } catch (const model::ValidationError& e) {
    EXPECT_EQ(e.field(), "days");
  }
  EXPECT_THROW(IssueIdentity(fs::path(scratch.path()) / "no-ca", Role::kWorker, "w1"), CertsError);
  EXPECT_FALSE(fs::exists(ca / "w1"));
}

// Why LoadIdentity refuses `folder` (its DdsConfigError's message); empty when it loads.
std::string LoadError(const fs::path& folder) {
  try {
    dds::LoadIdentity(folder.string());
  } catch (const dds::DdsConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Certs, AKeyOthersCanReadIsNotAnIdentity) {
  testing::ScratchDir scratch;
  const fs::path ca = fs::path(scratch.path()) / "ca";
  InitAuthority(ca);
  const fs::path folder = IssueIdentity(ca, Role::kWorker, "w1");
  fs::permissions(folder / dds::kKeyFile, fs::perms::group_read, fs::perm_options::add);
  EXPECT_NE(LoadError(folder).find("may be read by others"), std::string::npos) << LoadError(folder);
  // Each refusal for its own reason: with the key private again the identity loads, and without
  // its permissions it is refused for that alone.
  fs::permissions(folder / dds::kKeyFile, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  EXPECT_EQ(Mode(folder / dds::kKeyFile), 0600u);
  EXPECT_EQ(dds::LoadIdentity(folder).name, "w1");
  fs::remove(folder / dds::kPermissionsFile);
  EXPECT_NE(LoadError(folder).find(std::string("has no ") + dds::kPermissionsFile), std::string::npos) << LoadError(folder);
}

TEST(Certs, ThrowawayIdentitiesLiveInAPrivateFolderAndGoWithIt) {
  std::string folder;
  {
    ThrowawayIdentities run(2);
    folder = run.folder();
    EXPECT_EQ(Mode(folder), 0700u);
    EXPECT_EQ(dds::LoadIdentity(run.coordinator()).role, Role::kCoordinator);
    EXPECT_EQ(dds::LoadIdentity(run.worker(0)).role, Role::kWorker);
    EXPECT_EQ(dds::LoadIdentity(run.worker(1)).name, "run-worker-2");
    EXPECT_EQ(dds::LoadIdentity(run.client()).role, Role::kClient);
    EXPECT_TRUE(CertVerifies(fs::path(run.worker(1)) / dds::kCertFile,
                             fs::path(run.coordinator()) / dds::kIdentityCaFile));
  }
  EXPECT_FALSE(fs::exists(folder));
}

}  // namespace
}  // namespace hopsweep::certs
