#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

// Byte buffers handed from the thread that is done with them to the thread that fills the next
// one: the coordinator's loop gives back a stored batch's sample buffer, and the DDS results
// listener deserializes the next batch into it. A batch is a few hundred kB; a fresh buffer each
// time costs an allocation, a zero fill and page faults (a tenth of the coordinator's CPU), a kept
// one costs none of them. Thread-safe; at most `capacity` buffers of at most `max_bytes` each are
// kept, the rest are freed (so an outsized batch, hostile or not, is not held on to).

namespace hopsweep::coordinator {

class BufferPool {
 public:
  BufferPool(std::size_t capacity, std::size_t max_bytes) : capacity_(capacity), max_bytes_(max_bytes) {}

  // Keeps `buffer` (an empty or outsized one is freed) with its whole capacity in use, so that filling it
  // with no more bytes than that writes over it without first zeroing it (a vector grows by
  // value-initializing; it shrinks for free).
  void GiveBack(std::vector<std::uint8_t>&& buffer);
  // A kept buffer, or an empty one when none is kept.
  std::vector<std::uint8_t> Take();

  std::size_t kept() const;

 private:
  const std::size_t capacity_;
  const std::size_t max_bytes_;
  mutable std::mutex mutex_;
  std::vector<std::vector<std::uint8_t>> buffers_;
};

}  // namespace hopsweep::coordinator
