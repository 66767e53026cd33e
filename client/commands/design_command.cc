#include <ostream>
#include <thread>

#include "client/cli/command_list.h"
#include "client/design/design_json.h"
#include "client/design/design_search.h"
#include "client/design/local_evaluator.h"
#include "core/design/design_spec.h"

// hopsweep design SPEC: optimise a robot's design ([design], docs/design.md) and print the best
// design, or say plainly that no evaluated design is feasible (exit 3).

namespace hopsweep::client {
namespace {

struct DesignCommand {
  std::string spec_path;
  int threads = 0;  // 0: one per core
  bool json = false;
};

// Exit code of a search in which no evaluated design is feasible: it ran, but has no answer.
constexpr int kNoFeasibleDesign = 3;

int RunDesign(const DesignCommand& c, std::ostream& out) {
  const design::DesignSpec spec = design::LoadDesignFile(c.spec_path);
  const int threads = c.threads > 0 ? c.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const design::DesignRun run = design::SearchDesign(spec, [&](const std::vector<std::vector<double>>& designs) {
    return design::EvaluateHere(spec, designs, threads);
  });
  out << (c.json ? design::DesignRunToJson(spec, run).dump() + "\n" : design::DesignRunToText(spec, run));
  return run.best ? 0 : kNoFeasibleDesign;
}

}  // namespace

Registered AddDesign(CLI::App& sub) {
  auto c = std::make_shared<DesignCommand>();
  sub.add_option("spec", c->spec_path, "design spec (TOML with a [design] table)")->required();
  sub.add_option("--threads", c->threads, "evaluation threads (default: one per core)")->check(CLI::Range(0, 1024));
  sub.add_flag("--json", c->json, "print one JSON object");
  return Bind(c, RunDesign);
}

}  // namespace hopsweep::client
