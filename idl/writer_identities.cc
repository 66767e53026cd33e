#include "idl/writer_identities.h"

namespace hopsweep::dds {
namespace {

std::optional<PeerIdentity> FromPartitions(const std::vector<std::string>& partitions) {
  if (partitions.size() != 1) return std::nullopt;
  return ParseSubject(partitions.front());
}

}  // namespace

void WriterIdentities::OnWriter(const eprosima::fastrtps::rtps::GUID_t& writer, Event event,
                                const std::vector<std::string>& partitions) {
  std::lock_guard lock(mutex_);
  switch (event) {
    case Event::kDiscovered: writers_[writer] = FromPartitions(partitions); break;
    case Event::kChanged: {
      auto it = writers_.find(writer);
      const std::optional<PeerIdentity> now = FromPartitions(partitions);
      if (it == writers_.end() || !it->second || !now || !(*it->second == *now)) writers_[writer] = std::nullopt;
      break;
    }
    case Event::kRemoved: writers_.erase(writer); break;
  }
}

std::optional<PeerIdentity> WriterIdentities::Writer(const eprosima::fastrtps::rtps::GUID_t& writer) const {
  std::lock_guard lock(mutex_);
  auto it = writers_.find(writer);
  return it == writers_.end() ? std::nullopt : it->second;
}

std::optional<PeerIdentity> WriterIdentities::Participant(
    const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const {
  std::lock_guard lock(mutex_);
  std::optional<PeerIdentity> found;
  for (const auto& [guid, identity] : writers_) {
    if (guid.guidPrefix != prefix) continue;
    if (!identity || (found && !(*found == *identity))) return std::nullopt;
    found = identity;
  }
  return found;
}

}  // namespace hopsweep::dds
