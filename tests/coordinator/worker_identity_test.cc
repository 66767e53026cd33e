#include "coordinator/worker_identity.h"

#include <gtest/gtest.h>

namespace hopsweep::coordinator {
namespace {

const dds::PeerIdentity kWorkerB{"CN=worker-b,OU=worker,O=hopsweep", "worker-b", protocol::Role::kWorker};

TEST(WorkerIdentityTest, AnIdIsItsIdentitysNameOrThatNameAndASlash) {
  EXPECT_TRUE(WorkerIdBelongsTo("worker-b", kWorkerB));
  EXPECT_TRUE(WorkerIdBelongsTo("worker-b/node17-4242-1a2b", kWorkerB));
}

TEST(WorkerIdentityTest, AnotherWorkersIdOrAnIdThatOnlyStartsLikeTheNameIsRefused) {
  EXPECT_FALSE(WorkerIdBelongsTo("worker-a", kWorkerB));
  EXPECT_FALSE(WorkerIdBelongsTo("worker-bb", kWorkerB)) << "a name that merely begins like it";
  EXPECT_FALSE(WorkerIdBelongsTo("worker-", kWorkerB));
  EXPECT_FALSE(WorkerIdBelongsTo("", kWorkerB));
  EXPECT_FALSE(WorkerIdBelongsTo("x/worker-b", kWorkerB));
  EXPECT_FALSE(WorkerIdBelongsTo("worker-b", dds::PeerIdentity{})) << "an identity without a name";
}

}  // namespace
}  // namespace hopsweep::coordinator
