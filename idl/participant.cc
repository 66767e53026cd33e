#include "idl/participant.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <mutex>
#include <set>
#include <sstream>

#include "idl/hopsweepTypeObject.h"
#include "idl/security_qos.h"

namespace hopsweep::dds {
namespace {

using eprosima::fastrtps::types::ReturnCode_t;
namespace fdds = eprosima::fastdds::dds;

// Fast DDS keeps loaded profiles process-wide; load each file once.
void LoadProfiles(const std::string& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  if (loaded.count(file) > 0) return;
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsConfigError("cannot load DDS profile file " + file);
  }
  loaded.insert(file);
}

std::atomic<int> live_participants{0};

// Every reader of a secured participant reads all partitions; writers publish in their own.
constexpr const char* kEveryPartition = "*";

std::vector<std::string> PartitionNames(const eprosima::fastrtps::rtps::WriterProxyData& writer) {
  std::vector<std::string> names;
  for (const std::string& name : writer.m_qos.m_partition.getNames()) names.push_back(name);
  return names;
}

// Fast DDS before 2.10 has no DDS-Security in its discovery server, and a secured discovery
// client aborts on an assertion (SecurityManager::encode_rtps_message, checked here with
// 2.9.1): refused with the way out instead (docs/deploy.md).
// Fast DDS 2.9.1 (built with statistics, as Debian's is) fills the properties
// fastdds.physical_data.{host,user,process} when they are present and empty, as they are in a
// default DomainParticipantQos, and announces them in SPDP, which DDS-Security never encrypts:
// the host name, user name and process id in clear on every secured link
// (secure_multihost_test.sh). Removed, nothing is filled or sent; hopsweep reads no statistics.
void DropPhysicalData(fdds::DomainParticipantQos& qos) {
  auto& properties = qos.properties().properties();
  properties.erase(std::remove_if(properties.begin(), properties.end(),
                                  [](const auto& p) { return p.name().rfind("fastdds.physical_data.", 0) == 0; }),
                   properties.end());
}

void RefuseInsecureDiscovery(const fdds::DomainParticipantQos& qos, const DdsConfig& config) {
#if FASTRTPS_VERSION_MAJOR == 2 && FASTRTPS_VERSION_MINOR < 10
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  const DiscoveryProtocol_t protocol = qos.wire_protocol().builtin.discovery_config.discoveryProtocol;
  if (protocol != DiscoveryProtocol_t::SIMPLE) {
    throw DdsConfigError("identity " + config.identity + " with profile " + config.profile_file +
                   ": Fast DDS " FASTRTPS_VERSION_STR
                   " cannot secure a discovery server; use unicast initial peers "
                   "(deploy/dds/render-peers-profile.sh)");
  }
#else
  (void)qos, (void)config;
#endif
}

}  // namespace

// A secured participant's own listener: records each remote writer's partition (who it may
// say it is) and counts failed authentications, then hands every discovery callback to the
// caller's listener, if any. Status callbacks never come here (the participant's mask is none).
class Participant::Relay : public fdds::DomainParticipantListener {
 public:
  Relay(Participant& owner, fdds::DomainParticipantListener* next) : owner_(owner), next_(next) {}

  void on_participant_discovery(fdds::DomainParticipant* p,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    if (next_ != nullptr) next_->on_participant_discovery(p, std::move(info));
  }

  void on_subscriber_discovery(fdds::DomainParticipant* p,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    if (next_ != nullptr) next_->on_subscriber_discovery(p, std::move(info));
  }

  void on_publisher_discovery(fdds::DomainParticipant* p,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
    const WriterIdentities::Event event =
        info.status == Info::DISCOVERED_WRITER   ? WriterIdentities::Event::kDiscovered
        : info.status == Info::CHANGED_QOS_WRITER ? WriterIdentities::Event::kChanged
                                                  : WriterIdentities::Event::kRemoved;
    owner_.writers_.OnWriter(info.info.guid(), event, PartitionNames(info.info));
    if (next_ != nullptr) next_->on_publisher_discovery(p, std::move(info));
  }

  void onParticipantAuthentication(fdds::DomainParticipant* p,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status == eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) {
      ++owner_.unauthenticated_;
    }
    if (next_ != nullptr) next_->onParticipantAuthentication(p, std::move(info));
  }

 private:
  Participant& owner_;
  fdds::DomainParticipantListener* next_;
};

DdsConfig ResolveConfig(DdsConfig config) {
  if (config.profile_file.empty()) {
    const char* env = std::getenv("HOPSWEEP_DDS_PROFILE");
    config.profile_file = env && *env ? env : HOPSWEEP_DEFAULT_PROFILE_FILE;
  }
  if (config.domain_id < 0) {
    const char* env = std::getenv("HOPSWEEP_DOMAIN");
    config.domain_id = env && *env ? std::atoi(env) : 0;
  }
  if (config.identity == kNoIdentity) {
    config.identity.clear();
  } else if (config.identity.empty()) {
    const char* env = std::getenv("HOPSWEEP_IDENTITY");
    if (env && *env && std::string(env) != kNoIdentity) config.identity = env;
  }
  if (config.domain_id < 0 || config.domain_id > 232) {
    throw DdsConfigError("DDS domain id " + std::to_string(config.domain_id) +
                   " is outside the allowed range [0, 232]");
  }
  return config;
}

Participant::Participant(const DdsConfig& requested, const std::string& name,
                         fdds::DomainParticipantListener* listener) {
  // Content filters need the types' TypeObjects registered first.
  static std::once_flag types_registered;
  std::call_once(types_registered, [] {
    registerhopsweepTypes();
    // Fast DDS logs to stdout by default, into a command's output (`hopsweep submit` prints
    // the sweep id there): its messages go to stderr instead.
    auto consumer = std::make_unique<fdds::StdoutErrConsumer>();
    consumer->stderr_threshold(fdds::Log::Kind::Info);
    fdds::Log::ClearConsumers();
    fdds::Log::RegisterConsumer(std::move(consumer));
  });
  const DdsConfig config = ResolveConfig(requested);
  LoadProfiles(config.profile_file);
  domain_id_ = config.domain_id;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(config.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsConfigError("profile " + config.participant_profile + " not found in " +
                   config.profile_file);
  }
  qos.name(name);
  DropPhysicalData(qos);
  fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
  fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  if (!config.identity.empty()) {
    RefuseInsecureDiscovery(qos, config);
    identity_ = LoadIdentity(config.identity);
    AddSecurityProperties(config.identity, qos);
    publisher_qos.partition().push_back(identity_->subject.c_str());
    subscriber_qos.partition().push_back(kEveryPartition);
    relay_ = std::make_unique<Relay>(*this, listener);
    listener = relay_.get();
  }
  // The participant listener hears discovery only (not a status, so not masked); data
  // callbacks go to each reader's own listener.
  participant_ = factory->create_participant(config.domain_id, qos, listener,
                                             fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw DdsError("cannot create DDS participant " + name +
                   (identity_ ? " with identity " + config.identity +
                                    " (Fast DDS's messages above say which of its files it refused)"
                              : std::string()));
  }
  publisher_ = participant_->create_publisher(publisher_qos);
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create DDS publisher/subscriber for " + name);
  }
  ++live_participants;
}

Participant::~Participant() { Close(); }

void Participant::Close() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  participant_ = nullptr;
  --live_participants;
}

int FinishProcess(int code) {
  if (live_participants.load() != 0) return code;
  fdds::Log::Flush();  // Fast DDS's own log queue, drained by the teardown skipped here
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(code);
}

fdds::Topic* Participant::TopicFor(const std::string& topic_name, fdds::TopicDataType* type) {
  auto it = topics_.find(topic_name);
  if (it != topics_.end()) {
    delete type;
    return it->second;
  }
  // Type objects stay local (content filters need them) and are not sent in discovery: Fast
  // DDS 2.9.1's discovery server crashes decoding a type object with a sequence member.
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(false);
  fdds::TypeSupport support(type);
  support.register_type(participant_);
  fdds::Topic* topic =
      participant_->create_topic(topic_name, support.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw DdsError("cannot create topic " + topic_name);
  topics_[topic_name] = topic;
  return topic;
}

fdds::DataWriter* Participant::CreateWriter(fdds::Topic* topic, fdds::DataWriterListener* listener) {
  fdds::DataWriter* writer =
      publisher_->create_datawriter_with_profile(topic, topic->get_name(), listener);
  if (writer == nullptr) {
    throw DdsError("cannot create writer for " + topic->get_name() +
                   (identity_ ? " (identity " + identity_->subject + ": may its role publish it?)"
                              : " (is its data_writer profile in the XML file?)"));
  }
  return writer;
}

fdds::DataReader* Participant::CreateReader(fdds::Topic* topic,
                                            fdds::DataReaderListener* listener,
                                            const std::string& filter,
                                            const std::vector<std::string>& parameters) {
  fdds::TopicDescription* description = topic;
  if (!filter.empty()) {
    const std::string name = topic->get_name() + "_filtered_" + std::to_string(filtered_topics_++);
    description = participant_->create_contentfilteredtopic(name, topic, filter, parameters);
    if (description == nullptr) throw DdsError("cannot create filter '" + filter + "'");
  }
  fdds::DataReader* reader =
      subscriber_->create_datareader_with_profile(description, topic->get_name(), listener);
  if (reader == nullptr) {
    throw DdsError("cannot create reader for " + topic->get_name() +
                   (identity_ ? " (identity " + identity_->subject + ": may its role read it?)"
                              : " (is its data_reader profile in the XML file?)"));
  }
  return reader;
}

std::optional<PeerIdentity> Participant::SenderOf(const fdds::SampleInfo& info) const {
  if (!identity_) return std::nullopt;
  return writers_.Writer(info.sample_identity.writer_guid());
}

std::optional<PeerIdentity> Participant::PeerOf(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const {
  if (!identity_) return std::nullopt;
  return writers_.Participant(prefix);
}

std::string ParticipantKey(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  std::ostringstream out;
  out << prefix;
  return out.str();
}

}  // namespace hopsweep::dds
