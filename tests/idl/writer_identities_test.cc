#include "idl/writer_identities.h"

#include <gtest/gtest.h>

// A writer is known by the one partition it was discovered with, and never again once that
// partition changes.

namespace hopsweep::dds {
namespace {

using eprosima::fastrtps::rtps::GUID_t;
using Event = WriterIdentities::Event;

GUID_t Writer(unsigned char participant, unsigned char entity) {
  GUID_t guid;
  guid.guidPrefix.value[0] = participant;
  guid.entityId.value[3] = entity;
  return guid;
}

const std::string kW1 = SubjectFor("w1", protocol::Role::kWorker);
const std::string kAlice = SubjectFor("alice", protocol::Role::kClient);

TEST(WriterIdentities, ADiscoveredWriterIsItsPartitionsSubject) {
  WriterIdentities table;
  table.OnWriter(Writer(1, 1), Event::kDiscovered, {kW1});
  ASSERT_TRUE(table.Writer(Writer(1, 1)));
  EXPECT_EQ(table.Writer(Writer(1, 1))->role, protocol::Role::kWorker);
  EXPECT_EQ(table.Writer(Writer(1, 1))->name, "w1");
  EXPECT_FALSE(table.Writer(Writer(1, 2)));  // never discovered
  EXPECT_FALSE(table.Writer(Writer(2, 1)));
}

TEST(WriterIdentities, OnlyOneHopsweepSubjectPartitionNamesAWriter) {
  WriterIdentities table;
  table.OnWriter(Writer(1, 1), Event::kDiscovered, {});
  table.OnWriter(Writer(1, 2), Event::kDiscovered, {kW1, kAlice});
  table.OnWriter(Writer(1, 3), Event::kDiscovered, {"*"});
  table.OnWriter(Writer(1, 4), Event::kDiscovered, {"CN=w1,OU=worker,O=elsewhere"});
  for (unsigned char e = 1; e <= 4; ++e) EXPECT_FALSE(table.Writer(Writer(1, e))) << int(e);
}

TEST(WriterIdentities, AChangedPartitionIsNeverBelievedAgain) {
  WriterIdentities table;
  table.OnWriter(Writer(1, 1), Event::kDiscovered, {kAlice});
  table.OnWriter(Writer(1, 1), Event::kChanged, {kAlice});  // same: a QoS update
  EXPECT_TRUE(table.Writer(Writer(1, 1)));
  table.OnWriter(Writer(1, 1), Event::kChanged, {SubjectFor("root", protocol::Role::kAdmin)});
  EXPECT_FALSE(table.Writer(Writer(1, 1)));
  table.OnWriter(Writer(1, 1), Event::kChanged, {kAlice});  // and back: still not
  EXPECT_FALSE(table.Writer(Writer(1, 1)));
  table.OnWriter(Writer(1, 2), Event::kChanged, {kAlice});  // a change of a writer never discovered
  EXPECT_FALSE(table.Writer(Writer(1, 2)));
}

TEST(WriterIdentities, ARemovedWriterIsForgotten) {
  WriterIdentities table;
  table.OnWriter(Writer(1, 1), Event::kDiscovered, {kW1});
  table.OnWriter(Writer(1, 1), Event::kRemoved, {});
  EXPECT_FALSE(table.Writer(Writer(1, 1)));
}

TEST(WriterIdentities, AParticipantIsWhatAllItsWritersAgreeOn) {
  WriterIdentities table;
  table.OnWriter(Writer(1, 1), Event::kDiscovered, {kW1});
  table.OnWriter(Writer(1, 2), Event::kDiscovered, {kW1});
  table.OnWriter(Writer(2, 1), Event::kDiscovered, {kW1});
  table.OnWriter(Writer(2, 2), Event::kDiscovered, {kAlice});
  ASSERT_TRUE(table.Participant(Writer(1, 0).guidPrefix));
  EXPECT_EQ(table.Participant(Writer(1, 0).guidPrefix)->subject, kW1);
  EXPECT_FALSE(table.Participant(Writer(2, 0).guidPrefix));  // two subjects: neither
  EXPECT_FALSE(table.Participant(Writer(3, 0).guidPrefix));
}

}  // namespace
}  // namespace hopsweep::dds
