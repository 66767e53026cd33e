#include "idl/identity.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include "idl/participant.h"

// The subject layout CN=<name>,OU=<role>,O=hopsweep: every role round-trips, and anything else
// is not a hopsweep identity.

namespace hopsweep::dds {
namespace {

using protocol::Role;

TEST(Identity, EverySubjectRoundTrips) {
  for (Role role : {Role::kCoordinator, Role::kWorker, Role::kClient, Role::kViewer, Role::kAdmin}) {
    const std::string subject = SubjectFor("node-1.lab_a", role);
    const std::optional<PeerIdentity> parsed = ParseSubject(subject);
    ASSERT_TRUE(parsed) << subject;
    EXPECT_EQ(*parsed, (PeerIdentity{subject, "node-1.lab_a", role}));
  }
  EXPECT_EQ(SubjectFor("w1", Role::kWorker), "CN=w1,OU=worker,O=hopsweep");
}

TEST(Identity, OtherSubjectsAreNotIdentities) {
  for (const char* subject : {"", "CN=w1,OU=worker", "CN=w1,OU=worker,O=other", "CN=w1,OU=wizard,O=hopsweep",
                              "OU=worker,CN=w1,O=hopsweep", "CN=,OU=worker,O=hopsweep", "CN=a b,OU=worker,O=hopsweep",
                              "CN=w1,OU=worker,O=hopsweep,C=DE", "CN=w1,OU=worker,OU=admin,O=hopsweep", "*"}) {
    EXPECT_FALSE(ParseSubject(subject)) << subject;
  }
}

TEST(Identity, NamesAreShortPlainWords) {
  EXPECT_TRUE(ValidIdentityName("a"));
  EXPECT_TRUE(ValidIdentityName(std::string(64, 'x')));
  EXPECT_FALSE(ValidIdentityName(std::string(65, 'x')));
  EXPECT_FALSE(ValidIdentityName(""));
  // Characters that mean something in a subject, a partition pattern or a path are refused.
  for (const char* name : {"-w", ".w", "_w", "w,x", "w=x", "w*", "w?", "w[1]", "w/x", "w x", "w\\x"}) {
    EXPECT_FALSE(ValidIdentityName(name)) << name;
  }
}

// --identity, else $HOPSWEEP_IDENTITY, else none; "none" is none whatever the environment says.
TEST(Identity, TheFlagThenTheEnvironmentThenNone) {
  unsetenv("HOPSWEEP_IDENTITY");
  EXPECT_EQ(ResolveConfig({}).identity, "");
  EXPECT_EQ(ResolveConfig({"", -1, "hopsweep_participant", "/etc/id/w1"}).identity, "/etc/id/w1");
  setenv("HOPSWEEP_IDENTITY", "/etc/id/alice", 1);
  EXPECT_EQ(ResolveConfig({}).identity, "/etc/id/alice");
  EXPECT_EQ(ResolveConfig({"", -1, "hopsweep_participant", "/etc/id/w1"}).identity, "/etc/id/w1");
  EXPECT_EQ(ResolveConfig({"", -1, "hopsweep_participant", kNoIdentity}).identity, "");
  setenv("HOPSWEEP_IDENTITY", kNoIdentity, 1);
  EXPECT_EQ(ResolveConfig({}).identity, "");
  unsetenv("HOPSWEEP_IDENTITY");
}

const PeerIdentity kWorkerB{"CN=worker-b,OU=worker,O=hopsweep", "worker-b", protocol::Role::kWorker};

TEST(Identity, AWorkerIdIsItsIdentitysNameOrThatNameAndASlash) {
  EXPECT_TRUE(WorkerIdBelongsTo("worker-b", kWorkerB));
  EXPECT_TRUE(WorkerIdBelongsTo("worker-b/node17-4242-1a2b", kWorkerB));
}

TEST(Identity, AnotherWorkersIdOrAnIdThatOnlyStartsLikeTheNameIsNotAWorkersOwn) {
  EXPECT_FALSE(WorkerIdBelongsTo("worker-a", kWorkerB));
  EXPECT_FALSE(WorkerIdBelongsTo("worker-bb", kWorkerB)) << "a name that merely begins like it";
  EXPECT_FALSE(WorkerIdBelongsTo("worker-", kWorkerB));
  EXPECT_FALSE(WorkerIdBelongsTo("", kWorkerB));
  EXPECT_FALSE(WorkerIdBelongsTo("x/worker-b", kWorkerB));
  EXPECT_FALSE(WorkerIdBelongsTo("worker-b", PeerIdentity{})) << "an identity without a name";
}

TEST(Identity, WorkerIdForPrefixesOnlyAnIdThatIsNotTheIdentitys) {
  EXPECT_EQ(WorkerIdFor("worker-b", kWorkerB), "worker-b");
  EXPECT_EQ(WorkerIdFor("worker-b/n1", kWorkerB), "worker-b/n1");
  EXPECT_EQ(WorkerIdFor("local-42-0", kWorkerB), "worker-b/local-42-0");
  EXPECT_TRUE(WorkerIdBelongsTo(WorkerIdFor("worker-bb", kWorkerB), kWorkerB));
}

}  // namespace
}  // namespace hopsweep::dds
