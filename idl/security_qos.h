#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

// DDS-Security for one participant: the builtin plugins (PKI-DH authentication,
// Access-Permissions access control, AES-GCM-GMAC cryptography) pointed at the files of an
// identity folder (idl/identity.h), added to the QoS the XML profile gave. What is encrypted
// and who may do what is in the folder's signed governance and permissions, not here.

namespace hopsweep::dds {

void AddSecurityProperties(const std::string& identity_folder,
                           eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace hopsweep::dds
