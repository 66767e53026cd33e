#include "idl/security_qos.h"

#include <filesystem>

#include "idl/identity.h"

namespace hopsweep::dds {

void AddSecurityProperties(const std::string& identity_folder, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const std::filesystem::path folder = std::filesystem::absolute(identity_folder);
  // Fast DDS reads "file://" followed by the path, so an absolute path gives "file:///...".
  auto uri = [&](const char* file) { return "file://" + (folder / file).string(); };
  auto& properties = qos.properties().properties();
  auto add = [&](const std::string& name, const std::string& value) { properties.emplace_back(name, value); };
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(kIdentityCaFile));
  add("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(kCertFile));
  add("dds.sec.auth.builtin.PKI-DH.private_key", uri(kKeyFile));
  // Beside the identity rather than a flag: every program that takes --identity takes its CRL.
  if (std::filesystem::exists(folder / kCrlFile)) add("dds.sec.auth.builtin.PKI-DH.identity_crl", uri(kCrlFile));
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(kPermissionsCaFile));
  add("dds.sec.access.builtin.Access-Permissions.governance", uri(kGovernanceFile));
  add("dds.sec.access.builtin.Access-Permissions.permissions", uri(kPermissionsFile));
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace hopsweep::dds
