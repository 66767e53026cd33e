#include "client/cli/programs.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <unistd.h>
#include <vector>

namespace hopsweep::client {

std::string FindProgram(const std::string& name) {
  std::string env_name = "HOPSWEEP_";
  for (char c : name.substr(name.find('-') + 1)) env_name += static_cast<char>(std::toupper(c));
  env_name += "_BIN";
  if (const char* env = std::getenv(env_name.c_str()); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path dir = self.parent_path(), up = dir.parent_path();
    for (const auto& candidate : {dir / name, up / "worker" / name, up / "coordinator" / name, up / "client" / name,
                                  up / "libexec" / "hopsweep" / name, up.parent_path() / "bin" / name}) {
      if (std::filesystem::exists(candidate)) return candidate.string();
    }
  }
  return name;  // resolved through PATH by posix_spawnp / execvp
}

std::string ExecProgram(const std::string& name, int argc, const char* const* argv) {
  const std::string path = FindProgram(name);
  std::vector<char*> args;
  args.push_back(const_cast<char*>(path.c_str()));
  for (int i = 1; i < argc; ++i) args.push_back(const_cast<char*>(argv[i]));
  args.push_back(nullptr);
  execvp(path.c_str(), args.data());
  return "cannot start " + path + ": " + std::strerror(errno);
}

}  // namespace hopsweep::client
