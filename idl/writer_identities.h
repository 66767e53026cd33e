#pragma once

#include <fastdds/rtps/common/Guid.h>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "idl/identity.h"

// Who wrote a sample, on a secured domain.
//
// Fast DDS 2.9.1 does not let an application read the certificate a remote participant
// authenticated with: the subject in its IdentityToken ("dds.cert.sn") is what the peer
// announces in plain SPDP, never compared with the handshake's certificate, and replaced by any
// later SPDP packet for that GUID (docs/security.md). So hopsweep ties writers to subjects with
// the one thing access control does check per writer: partitions. Every hopsweep writer
// publishes in exactly one partition, its own certificate subject, and each identity's signed
// permissions allow it to publish in that partition only. Fast DDS checks a remote writer's
// partitions against the signed permissions of the participant that authenticated (in SEDP,
// itself encrypted) before matching it, so a writer that delivers data publishes in a partition
// its certificate's permissions allow: its own subject.
//
// This table remembers each remote writer's partition as discovery reports it. A writer whose
// partition later changes is never believed again (hopsweep never changes one, and the check
// that matched it was made for the old one).

namespace hopsweep::dds {

class WriterIdentities {
 public:
  enum class Event { kDiscovered, kChanged, kRemoved };

  void OnWriter(const eprosima::fastrtps::rtps::GUID_t& writer, Event event,
                const std::vector<std::string>& partitions);

  // Unset: unknown writer, or one whose partition is not a hopsweep subject or has changed.
  std::optional<PeerIdentity> Writer(const eprosima::fastrtps::rtps::GUID_t& writer) const;
  // The identity of a remote participant, from its writers (unset when none is known or they
  // disagree).
  std::optional<PeerIdentity> Participant(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::optional<PeerIdentity>> writers_;
};

}  // namespace hopsweep::dds
