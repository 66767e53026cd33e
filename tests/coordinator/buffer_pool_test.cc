#include "coordinator/buffer_pool.h"

#include <gtest/gtest.h>

#include <thread>

// The pool hands back what it was given, whole, keeps no more than its capacity, and keeps a
// buffer in a state that a later, no larger fill overwrites without growing it.

namespace hopsweep::coordinator {
namespace {

TEST(BufferPoolTest, AGivenBufferComesBackWithItsStorageAndWholeCapacityInUse) {
  BufferPool pool(4, 1 << 20);
  std::vector<std::uint8_t> buffer(1000, 7);
  buffer.resize(600);  // a smaller batch was read into it last
  const std::uint8_t* storage = buffer.data();
  const std::size_t capacity = buffer.capacity();
  pool.GiveBack(std::move(buffer));
  std::vector<std::uint8_t> back = pool.Take();
  EXPECT_EQ(back.data(), storage) << "the same allocation, not a copy";
  EXPECT_EQ(back.size(), capacity) << "sized to its capacity: a fill up to it needs no zeroing";
  back.resize(900);  // what a deserializer does for a 900-byte batch
  EXPECT_EQ(back.data(), storage) << "no reallocation for a batch that fits";
  EXPECT_TRUE(pool.Take().empty()) << "nothing left";
}

TEST(BufferPoolTest, KeepsAtMostItsCapacityAndDropsEmptyAndOutsizedBuffers) {
  BufferPool pool(2, 1000);
  pool.GiveBack({});  // a moved-from vector: nothing to keep
  pool.GiveBack(std::vector<std::uint8_t>(1001));  // a batch far larger than any real one
  EXPECT_EQ(pool.kept(), 0u);
  pool.GiveBack(std::vector<std::uint8_t>(1000));
  EXPECT_EQ(pool.kept(), 1u);
  EXPECT_EQ(pool.Take().size(), 1000u);
  for (int i = 0; i < 5; ++i) pool.GiveBack(std::vector<std::uint8_t>(64));
  EXPECT_EQ(pool.kept(), 2u);
  EXPECT_EQ(pool.Take().size(), 64u);
  EXPECT_EQ(pool.Take().size(), 64u);
  EXPECT_TRUE(pool.Take().empty());
}

TEST(BufferPoolTest, OneThreadGivesBackWhileAnotherTakes) {
  // The loop gives back, the listener takes: every buffer taken is one that was given, whole.
  BufferPool pool(8, 1 << 20);
  constexpr int kBuffers = 2000;
  std::thread giver([&] {
    for (int i = 0; i < kBuffers; ++i) pool.GiveBack(std::vector<std::uint8_t>(128, 1));
  });
  int taken = 0;
  for (int i = 0; i < 20 * kBuffers && taken < kBuffers / 100; ++i) {
    std::vector<std::uint8_t> b = pool.Take();
    if (b.empty()) continue;
    ASSERT_EQ(b.size(), 128u);
    ASSERT_EQ(b.front(), 1);
    ++taken;
  }
  giver.join();
  EXPECT_LE(pool.kept(), 8u);
}

}  // namespace
}  // namespace hopsweep::coordinator
