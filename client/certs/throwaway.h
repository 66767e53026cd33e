#pragma once

#include <string>
#include <vector>

// Identities for one `hopsweep run --secure`: a CA of its own, a coordinator, N workers and
// the run's own client, in a private (0700) temporary folder under $TMPDIR (else /tmp) that is
// deleted when this object goes. They are valid for a day and trusted by nothing else: a
// process outside the run cannot join its domain, and a killed run leaves only that folder
// (hopsweep-run-identities.*), which no other run reads.

namespace hopsweep::certs {

class ThrowawayIdentities {
 public:
  explicit ThrowawayIdentities(int workers);
  ~ThrowawayIdentities();
  ThrowawayIdentities(const ThrowawayIdentities&) = delete;
  ThrowawayIdentities& operator=(const ThrowawayIdentities&) = delete;

  // Identity folders, for dds::DdsConfig::identity or --identity.
  const std::string& coordinator() const { return coordinator_; }
  const std::string& worker(int index) const { return workers_.at(static_cast<std::size_t>(index)); }
  const std::string& client() const { return client_; }
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_;
  std::string coordinator_;
  std::vector<std::string> workers_;
  std::string client_;
};

}  // namespace hopsweep::certs
