#include "coordinator/buffer_pool.h"

namespace hopsweep::coordinator {

void BufferPool::GiveBack(std::vector<std::uint8_t>&& buffer) {
  if (buffer.capacity() == 0 || buffer.capacity() > max_bytes_) return;
  buffer.resize(buffer.capacity());
  std::lock_guard lock(mutex_);
  if (buffers_.size() < capacity_) buffers_.push_back(std::move(buffer));
}

std::vector<std::uint8_t> BufferPool::Take() {
  std::lock_guard lock(mutex_);
  if (buffers_.empty()) return {};
  std::vector<std::uint8_t> buffer = std::move(buffers_.back());
  buffers_.pop_back();
  return buffer;
}

std::size_t BufferPool::kept() const {
  std::lock_guard lock(mutex_);
  return buffers_.size();
}

}  // namespace hopsweep::coordinator
