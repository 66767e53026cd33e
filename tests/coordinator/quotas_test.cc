#include "coordinator/quotas.h"

#include <gtest/gtest.h>

// The per-owner quotas a submit is checked against: only the owner's running sweeps count, the
// points still to compute are what a queued-points quota bounds, and every refusal names the
// quota, the count and the limit.

namespace hopsweep::coordinator {
namespace {

protocol::Progress Sweep(const std::string& owner, protocol::SweepState state, std::uint64_t total, std::uint64_t done) {
  protocol::Progress p;
  p.owner = owner;
  p.state = state;
  p.total = total;
  p.done = done;
  return p;
}

const std::string kAlice = "CN=alice,OU=client,O=hopsweep";
const std::string kBob = "CN=bob,OU=client,O=hopsweep";

TEST(QuotaRefusal, NoQuotasRefuseNothing) {
  const std::vector<protocol::Progress> sweeps(50, Sweep(kAlice, protocol::SweepState::kRunning, 1'000'000, 0));
  EXPECT_FALSE(QuotaRefusal({}, kAlice, 1'000'000'000, sweeps));
}

TEST(QuotaRefusal, RunningSweepsCountPerOwnerAndOnlyWhileRunning) {
  const Quotas q{2, 0};
  std::vector<protocol::Progress> sweeps = {Sweep(kAlice, protocol::SweepState::kRunning, 10, 0),
                                            Sweep(kAlice, protocol::SweepState::kDone, 10, 10),
                                            Sweep(kAlice, protocol::SweepState::kCancelled, 10, 3),
                                            Sweep(kBob, protocol::SweepState::kRunning, 10, 0),
                                            Sweep(kBob, protocol::SweepState::kRunning, 10, 0)};
  EXPECT_FALSE(QuotaRefusal(q, kAlice, 10, sweeps));  // one running: a second is allowed
  const std::optional<std::string> bob = QuotaRefusal(q, kBob, 10, sweeps);
  ASSERT_TRUE(bob);
  EXPECT_NE(bob->find(kBob + " has 2 running sweep(s), at most 2 allowed (hopsweep-coordinator --max-running-sweeps)"),
            std::string::npos) << *bob;
}

TEST(QuotaRefusal, QueuedPointsAreWhatRunningSweepsStillMiss) {
  const Quotas q{0, 1000};
  const std::vector<protocol::Progress> sweeps = {Sweep(kAlice, protocol::SweepState::kRunning, 900, 500),
                                                  Sweep(kBob, protocol::SweepState::kRunning, 5000, 0)};
  EXPECT_FALSE(QuotaRefusal(q, kAlice, 600, sweeps));  // 400 missing + 600 = the limit
  const std::optional<std::string> over = QuotaRefusal(q, kAlice, 601, sweeps);
  ASSERT_TRUE(over);
  EXPECT_NE(over->find("601 points beside the 400 still to compute"), std::string::npos) << *over;
  EXPECT_NE(over->find("exceed the 1000 allowed (hopsweep-coordinator --max-queued-points)"), std::string::npos) << *over;
}

TEST(QuotaRefusal, AnUnsecuredDomainIsOneOwner) {
  const std::vector<protocol::Progress> sweeps = {Sweep("", protocol::SweepState::kRunning, 10, 0)};
  const std::optional<std::string> r = QuotaRefusal({1, 0}, "", 10, sweeps);
  ASSERT_TRUE(r);
  EXPECT_NE(r->find("unsecured: one owner for all"), std::string::npos) << *r;
}

}  // namespace
}  // namespace hopsweep::coordinator
