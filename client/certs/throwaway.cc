#include "client/certs/throwaway.h"

#include <cstdlib>
#include <filesystem>

#include "client/certs/authority.h"
#include "client/certs/certs_error.h"

namespace hopsweep::certs {
namespace {

constexpr int kThrowawayDays = 1;

std::string PrivateTempFolder() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/hopsweep-run-identities.XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) throw CertsError("cannot create a private folder " + pattern);
  return pattern;  // mkdtemp makes it 0700
}

}  // namespace

ThrowawayIdentities::ThrowawayIdentities(int workers) : folder_(PrivateTempFolder()) {
  try {
    InitAuthority(folder_, kThrowawayDays);
    const IssueOptions options{kThrowawayDays, false};
    coordinator_ = IssueIdentity(folder_, protocol::Role::kCoordinator, "run-coordinator", options);
    for (int i = 1; i <= workers; ++i) {
      workers_.push_back(IssueIdentity(folder_, protocol::Role::kWorker, "run-worker-" + std::to_string(i), options));
    }
    client_ = IssueIdentity(folder_, protocol::Role::kClient, "run-client", options);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
    throw;
  }
}

ThrowawayIdentities::~ThrowawayIdentities() {
  std::error_code ignored;
  std::filesystem::remove_all(folder_, ignored);
}

}  // namespace hopsweep::certs
