#include "core/protocol/states.h"

#include <gtest/gtest.h>

// Each enum's Name and Parse are inverses, and the names are the ones stored in databases and
// printed in JSON (changing one would make older files unreadable).

namespace hopsweep::protocol {
namespace {

TEST(SweepStateTest, NamesRoundTripAndAreTheStoredOnes) {
  EXPECT_EQ(Name(SweepState::kRunning), "running");
  EXPECT_EQ(Name(SweepState::kDone), "done");
  EXPECT_EQ(Name(SweepState::kCancelled), "cancelled");
  EXPECT_EQ(Name(SweepState::kHeld), "held");
  EXPECT_EQ(Name(SweepState::kIncomplete), "incomplete");
  for (SweepState s : {SweepState::kRunning, SweepState::kDone, SweepState::kCancelled, SweepState::kHeld,
                       SweepState::kIncomplete}) {
    EXPECT_EQ(ParseSweepState(Name(s)), s);
  }
  EXPECT_FALSE(ParseSweepState("paused").has_value());
  EXPECT_FALSE(HasEnded(SweepState::kRunning));
  EXPECT_TRUE(HasEnded(SweepState::kDone));
  EXPECT_TRUE(HasEnded(SweepState::kCancelled));
  EXPECT_TRUE(HasEnded(SweepState::kHeld)) << "workers drop a held sweep's jobs";
  EXPECT_TRUE(HasEnded(SweepState::kIncomplete)) << "until retried, nothing of it is scheduled";
}

TEST(ControlCommandTest, NamesRoundTrip) {
  for (ControlCommand c : {ControlCommand::kSubmit, ControlCommand::kCancel, ControlCommand::kList,
                           ControlCommand::kStatus, ControlCommand::kQuery, ControlCommand::kRetry,
                           ControlCommand::kRecordDesign}) {
    EXPECT_EQ(ParseControlCommand(Name(c)), c);
  }
  EXPECT_EQ(Name(ControlCommand::kSubmit), "submit");
  EXPECT_EQ(Name(ControlCommand::kRetry), "retry");
  EXPECT_EQ(Name(ControlCommand::kRecordDesign), "record-design");
  EXPECT_FALSE(ParseControlCommand("frobnicate").has_value());
}

TEST(SampleRoleTest, OnlyTheThreeRoleNumbersParse) {
  EXPECT_EQ(ParseSampleRole(0), SampleRole::kGridPoint);
  EXPECT_EQ(ParseSampleRole(1), SampleRole::kEvaluation);
  EXPECT_EQ(ParseSampleRole(2), SampleRole::kOptimum);
  EXPECT_FALSE(ParseSampleRole(3).has_value());
}

}  // namespace
}  // namespace hopsweep::protocol
