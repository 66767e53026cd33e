#include "client/cli/dds_options.h"

namespace hopsweep::client {

void AddDdsOptions(CLI::App& sub, DdsOptions& dds, bool with_identity) {
  sub.add_option("--domain", dds.domain, "DDS domain id (default $HOPSWEEP_DOMAIN or 0)");
  sub.add_option("--dds-profile", dds.profile, "Fast DDS XML profile file");
  sub.add_option("--timeout", dds.timeout_s, "seconds to wait for the coordinator (default 10)");
  if (with_identity) {
    sub.add_option("--identity", dds.identity,
                   "identity folder of a secured domain (default $HOPSWEEP_IDENTITY; none: unsecured)");
  }
}

}  // namespace hopsweep::client
