#include "client/certs/revocation.h"

#include <gtest/gtest.h>
#include <openssl/pem.h>
#include <openssl/x509_vfy.h>

#include <filesystem>
#include <memory>

#include "client/certs/authority.h"
#include "client/certs/certs_error.h"
#include "client/certs/pki.h"
#include "idl/identity.h"
#include "tests/scratch_dir.h"

// `hopsweep certs revoke`: the CRL it writes makes the check Fast DDS's PKI-DH plugin runs
// (X509_verify_cert against the identity CA with CRL checking, once identity_crl is set) refuse
// exactly the revoked identities, in every identity folder, and keeps earlier revocations.

namespace hopsweep::certs {
namespace {

namespace fs = std::filesystem;
using Crl = std::unique_ptr<X509_CRL, ssl::Freer<X509_CRL_free>>;
using Context = std::unique_ptr<X509_STORE_CTX, ssl::Freer<X509_STORE_CTX_free>>;

// X509_V_OK or the reason `cert` does not verify against `ca`, with `crl` when given.
int Verify(const fs::path& cert, const fs::path& ca, const fs::path* crl) {
  ssl::Store store(X509_STORE_new());
  ssl::Cert ca_cert = ReadCert(ca.string());
  X509_STORE_add_cert(store.get(), ca_cert.get());
  if (crl != nullptr) {
    ssl::Bio in(BIO_new_file(crl->c_str(), "r"));
    Crl list(PEM_read_bio_X509_CRL(in.get(), nullptr, nullptr, nullptr));
    EXPECT_NE(list, nullptr);
    X509_STORE_add_crl(store.get(), list.get());
    X509_STORE_set_flags(store.get(), X509_V_FLAG_CRL_CHECK);
  }
  ssl::Cert leaf = ReadCert(cert.string());
  Context context(X509_STORE_CTX_new());
  X509_STORE_CTX_init(context.get(), store.get(), leaf.get(), nullptr);
  return X509_verify_cert(context.get()) == 1 ? X509_V_OK : X509_STORE_CTX_get_error(context.get());
}

class RevocationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InitAuthority(ca_.string());
    for (const char* name : {"alice", "bob", "carol"}) IssueIdentity(ca_.string(), protocol::Role::kClient, name);
  }
  fs::path Cert(const char* name) const { return ca_ / name / dds::kCertFile; }
  fs::path Ca(const char* name) const { return ca_ / name / dds::kIdentityCaFile; }

  hopsweep::testing::ScratchDir dir_{"revocation"};
  fs::path ca_ = fs::path(dir_.path()) / "ca";
};

TEST_F(RevocationTest, TheRevokedIdentityIsRefusedAndTheOthersKept) {
  // Without a CRL every identity verifies: the revoked one would still be let in.
  EXPECT_EQ(Verify(Cert("alice"), Ca("bob"), nullptr), X509_V_OK);

  const Revocation r = RevokeIdentity(ca_.string(), "alice");
  EXPECT_EQ(r.crl_path, (ca_ / dds::kCrlFile).string());
  ASSERT_EQ(r.revoked_serials.size(), 1u);
  ASSERT_EQ(r.updated_folders.size(), 3u);  // every identity folder under the CA, alice's too
  for (const char* holder : {"alice", "bob", "carol"}) {
    const fs::path crl = ca_ / holder / dds::kCrlFile;
    ASSERT_TRUE(fs::exists(crl)) << crl;
    EXPECT_EQ(Verify(Cert("alice"), Ca(holder), &crl), X509_V_ERR_CERT_REVOKED) << holder;
    EXPECT_EQ(Verify(Cert("bob"), Ca(holder), &crl), X509_V_OK) << holder;
    EXPECT_EQ(Verify(Cert("carol"), Ca(holder), &crl), X509_V_OK) << holder;
  }
}

TEST_F(RevocationTest, EarlierRevocationsStayAndARepeatAddsNothing) {
  RevokeIdentity(ca_.string(), "alice");
  RevokeIdentity(ca_.string(), "bob");
  const Revocation again = RevokeIdentity(ca_.string(), "bob");
  EXPECT_EQ(again.revoked_serials.size(), 2u);
  const fs::path crl = ca_ / "carol" / dds::kCrlFile;
  EXPECT_EQ(Verify(Cert("alice"), Ca("carol"), &crl), X509_V_ERR_CERT_REVOKED);
  EXPECT_EQ(Verify(Cert("bob"), Ca("carol"), &crl), X509_V_ERR_CERT_REVOKED);
  EXPECT_EQ(Verify(Cert("carol"), Ca("carol"), &crl), X509_V_OK);
}

TEST_F(RevocationTest, AReissuedIdentityIsNotRevokedByItsOldCertificatesEntry) {
  RevokeIdentity(ca_.string(), "alice");
  IssueIdentity(ca_.string(), protocol::Role::kClient, "alice", {kIdentityDays, true});  // rotation
  const fs::path crl = ca_ / "bob" / dds::kCrlFile;
  EXPECT_EQ(Verify(Cert("alice"), Ca("bob"), &crl), X509_V_OK);
}

TEST_F(RevocationTest, UnknownIdentitiesAndForeignCertificatesAreRefusedByName) {
  try {
    RevokeIdentity(ca_.string(), "mallory");
    FAIL() << "revoked an identity that does not exist";
  } catch (const CertsError& e) {
    EXPECT_NE(std::string(e.what()).find("no identity mallory"), std::string::npos) << e.what();
  }
  const fs::path other = fs::path(dir_.path()) / "other";
  InitAuthority(other.string());
  IssueIdentity(other.string(), protocol::Role::kClient, "dave");
  fs::rename(other / "dave", ca_ / "dave");
  try {
    RevokeIdentity(ca_.string(), "dave");
    FAIL() << "revoked a certificate of another CA";
  } catch (const CertsError& e) {
    EXPECT_NE(std::string(e.what()).find("was not issued by the identity CA"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(ca_ / dds::kCrlFile));  // a refused revocation writes nothing
}

}  // namespace
}  // namespace hopsweep::certs
