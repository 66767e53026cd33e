#include "core/spec/verify_pick.h"

#include <cmath>

namespace hopsweep::spec {
namespace {

// FNV-1a over the id, then the job mixed in with splitmix64's finaliser: fixed arithmetic, the
// same in every build and on every machine (std::hash promises neither).
std::uint64_t Mix(std::string_view sweep_id, std::uint64_t job) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : sweep_id) h = (h ^ c) * 0x100000001b3ull;
  std::uint64_t z = h + 0x9e3779b97f4a7c15ull * (job + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

bool IsVerifiedJob(std::string_view sweep_id, std::uint64_t job, double fraction) {
  if (!(fraction > 0.0)) return false;
  if (fraction >= 1.0) return true;
  // The top 53 bits as a uniform number in [0, 1).
  const double u = static_cast<double>(Mix(sweep_id, job) >> 11) * 0x1.0p-53;
  return u < fraction;
}

}  // namespace hopsweep::spec
