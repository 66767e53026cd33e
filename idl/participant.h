#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "idl/dds_error.h"
#include "idl/identity.h"
#include "idl/writer_identities.h"

// The one place hopsweep creates DDS participants. Everything about the network — transports,
// discovery (initial peers or a discovery server), leases, security — comes from an XML
// profile file, so changing any of it is a profile change, not a code change:
//   file:    --dds-profile FILE, else $HOPSWEEP_DDS_PROFILE, else deploy/dds/hopsweep-local.xml
//   domain:  --domain N, else $HOPSWEEP_DOMAIN, else 0
//   identity: --identity DIR/NAME, else $HOPSWEEP_IDENTITY, else none (an unsecured domain);
//             --identity none: none, whatever the environment says (kNoIdentity)
// QoS for each topic's writer and reader is the data_writer / data_reader profile named after
// the topic. Participant owns every entity it creates and deletes them all on destruction.
//
// With an identity (idl/identity.h) the participant authenticates with its certificate, and
// its governance and permissions decide what it may publish and read (docs/security.md); its
// writers publish in one partition, its certificate subject, and its readers read every
// partition, so receivers can tell who wrote each sample (SenderOf, idl/writer_identities.h).
// Without one, nothing of this applies and nothing changes.

namespace hopsweep::dds {

// An identity setting that means "unsecured", even with $HOPSWEEP_IDENTITY set (`hopsweep run`
// starts its own domain, and its workers inherit the caller's environment).
inline constexpr const char* kNoIdentity = "none";

struct DdsConfig {
  std::string profile_file;  // empty: environment, then the built-in default path
  int domain_id = -1;        // < 0: environment, then 0
  std::string participant_profile = "hopsweep_participant";
  std::string identity = {};  // identity folder; empty: environment, then none; kNoIdentity: none
};

// Fills the empty fields from the environment and defaults (identity: empty when unsecured).
DdsConfig ResolveConfig(DdsConfig config);

class Participant {
 public:
  Participant(const DdsConfig& config, const std::string& name,
              eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
  ~Participant();  // Close()
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // Registers the type (once) and creates or finds the topic.
  eprosima::fastdds::dds::Topic* TopicFor(const std::string& topic_name,
                                          eprosima::fastdds::dds::TopicDataType* type);

  eprosima::fastdds::dds::DataWriter* CreateWriter(
      eprosima::fastdds::dds::Topic* topic,
      eprosima::fastdds::dds::DataWriterListener* listener = nullptr);

  // filter: a ContentFilteredTopic expression ("worker_id = %0") with its parameters, or empty.
  eprosima::fastdds::dds::DataReader* CreateReader(
      eprosima::fastdds::dds::Topic* topic,
      eprosima::fastdds::dds::DataReaderListener* listener = nullptr,
      const std::string& filter = "", const std::vector<std::string>& parameters = {});

  // Deletes every entity and the DDS participant; no listener is called once it returns, and
  // until then a listener may still use this object (its owner closes it first, then lets it
  // go: a unique_ptr's reset() clears the pointer before the destructor runs).
  void Close();

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  int domain_id() const { return domain_id_; }

  // This participant's own identity; unset on an unsecured domain.
  const std::optional<PeerIdentity>& identity() const { return identity_; }
  bool secured() const { return identity_.has_value(); }
  // Who wrote a sample this participant read: the subject and role its permissions allow the
  // writer to publish as. Unset when the domain is not secured, or when the writer is not one
  // whose identity is known (treat it as a stranger). Thread-safe; callable from listeners.
  std::optional<PeerIdentity> SenderOf(const eprosima::fastdds::dds::SampleInfo& info) const;
  // The identity of a remote participant (dds::ParticipantKey's prefix), from its writers.
  std::optional<PeerIdentity> PeerOf(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;
  // Remote participants whose authentication failed (another CA, a bad handshake).
  std::uint64_t unauthenticated_participants() const { return unauthenticated_.load(); }

 private:
  class Relay;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  int filtered_topics_ = 0;
  int domain_id_ = 0;
  std::optional<PeerIdentity> identity_;
  WriterIdentities writers_;
  std::atomic<std::uint64_t> unauthenticated_{0};
  // Secured only: records writers' partitions, forwards discovery to the caller's listener.
  // The DDS participant is deleted in ~Participant's body, before this goes.
  std::unique_ptr<Relay> relay_;
};

// What main() returns, ending the process early when no Participant is left: then it flushes
// stdout and stderr and calls std::_Exit(code), skipping static destructors. Fast DDS 2.9's
// factory teardown at exit (RTPSDomain::stopAll) sleeps a fixed 100 ms even with every
// participant already deleted, and each worker, coordinator and `hopsweep` command paid it
// (`hopsweep run` waits for its workers, so it paid it twice). Our own resources (databases,
// participants) are all closed by their owners before main() returns. With a participant
// still alive it only returns `code`, for the normal exit.
int FinishProcess(int code);

// Guid prefix of the participant that wrote a sample / that discovery reports, as text: ties a
// worker's messages to its participant so a lost participant names its worker.
std::string ParticipantKey(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

}  // namespace hopsweep::dds
