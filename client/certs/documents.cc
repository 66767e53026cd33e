#include "client/certs/documents.h"

#include "idl/topics.h"

namespace hopsweep::certs {
namespace {

// DDS domain ids hopsweep accepts (dds::ResolveConfig).
constexpr const char* kDomains = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

std::string Time(std::time_t t) {
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

std::string Criteria(const char* kind, const std::vector<std::string>& topics, const std::string& partition) {
  if (topics.empty()) return "";
  std::string xml = std::string("        <") + kind + ">\n          <topics>";
  for (const std::string& t : topics) xml += "<topic>" + t + "</topic>";
  xml += "</topics>\n          <partitions><partition>" + partition + "</partition></partitions>\n        </" +
         kind + ">\n";
  return xml;
}

}  // namespace

RoleTopics TopicsOf(protocol::Role role) {
  switch (role) {
    case protocol::Role::kCoordinator:
      return {{dds::kAssignmentTopic, dds::kProgressTopic, dds::kControlReplyTopic},
              {dds::kResultTopic, dds::kWorkRequestTopic, dds::kControlRequestTopic}};
    case protocol::Role::kWorker:
      return {{dds::kResultTopic, dds::kWorkRequestTopic}, {dds::kAssignmentTopic, dds::kProgressTopic}};
    // A viewer sends control requests too (list, status, query): which commands each role may
    // send is checked by the coordinator, which reads the role from the writer's partition.
    case protocol::Role::kClient:
    case protocol::Role::kViewer:
    case protocol::Role::kAdmin:
      return {{dds::kControlRequestTopic}, {dds::kControlReplyTopic, dds::kProgressTopic}};
  }
  return {};
}

std::string GovernanceXml() {
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )") + kDomains + R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string PermissionsXml(const dds::PeerIdentity& identity, const Validity& validity) {
  const RoleTopics topics = TopicsOf(identity.role);
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" + identity.name + R"(">
      <subject_name>)" + identity.subject + R"(</subject_name>
      <validity><not_before>)" + Time(validity.not_before) + "</not_before><not_after>" +
         Time(validity.not_after) + R"(</not_after></validity>
      <allow_rule>
        )" + kDomains + "\n" +
         Criteria("publish", topics.publish, identity.subject) + Criteria("subscribe", topics.subscribe, "*") +
         R"(      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

}  // namespace hopsweep::certs
