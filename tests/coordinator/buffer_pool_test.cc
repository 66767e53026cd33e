#include "coordinator/buffer_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <set>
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
  // The loop gives back, the listener takes: every buffer taken is one that was given, whole,
  // and none is handed out twice. Each given buffer carries its serial number in every byte
  // group, so a torn or repeated hand-over shows.
  BufferPool pool(8, 1 << 20);
  constexpr std::size_t kWanted = 200;  // buffers the taker must get while the giver gives
  constexpr std::size_t kBytes = 128;
  std::atomic<bool> stop{false};
  std::thread giver([&] {
    for (std::uint32_t serial = 0; !stop.load(); ++serial) {
      std::vector<std::uint8_t> b(kBytes);
      for (std::size_t i = 0; i < kBytes; i += 4) std::memcpy(b.data() + i, &serial, 4);
      pool.GiveBack(std::move(b));
    }
  });
  std::set<std::uint32_t> serials;
  // Far above what 200 hand-overs take even on a loaded machine (microseconds each).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (serials.size() < kWanted && std::chrono::steady_clock::now() < deadline) {
    std::vector<std::uint8_t> b = pool.Take();
    if (b.empty()) {
      std::this_thread::yield();
      continue;
    }
    ASSERT_GE(b.size(), kBytes);
    std::uint32_t serial = 0;
    std::memcpy(&serial, b.data(), 4);
    for (std::size_t i = 4; i < kBytes; i += 4) {
      std::uint32_t again = 0;
      std::memcpy(&again, b.data() + i, 4);
      ASSERT_EQ(again, serial) << "a buffer came back torn";
    }
    ASSERT_TRUE(serials.insert(serial).second) << "buffer " << serial << " was handed out twice";
  }
  stop = true;
  giver.join();
  EXPECT_EQ(serials.size(), kWanted) << "the taker got too few of the buffers given meanwhile";
  EXPECT_LE(pool.kept(), 8u);
}

}  // namespace
}  // namespace hopsweep::coordinator
