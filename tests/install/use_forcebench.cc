// Runs one scenario through the library and prints its overshoot, as a user's program would.
//   use_forcebench SCENARIO RUN_PATTERN     (SCENARIO "-": the package's shipped
//                                            paper-sim/plane.json, found by fb::DataPath)
#include <cstdio>
#include <string>

#include "forcebench.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: use_forcebench SCENARIO RUN_PATTERN\n");
    return 2;
  }
  try {
    const std::string file = std::string(argv[1]) == "-"
                                 ? fb::DataPath(fb::Data::kSuites) + "/paper-sim/plane.json"
                                 : argv[1];
    const std::vector<fb::Scenario> runs = fb::LoadScenarioFile(file, {}, {argv[2]});
    if (runs.size() != 1) {
      std::fprintf(stderr, "expected one run, got %zu\n", runs.size());
      return 2;
    }
    fb::PreparedRun prepared = fb::Prepare(runs[0]);
    const fb::RunResult r = fb::Simulate(prepared, fb::RunOptions{});
    std::printf("%s %s overshoot_pct=%.17g warnings=%zu\n", r.name.c_str(),
                fb::OutcomeName(r.outcome), r.force_true.contact.overshoot_pct,
                r.mujoco_warnings.size());
    return r.outcome == fb::Outcome::kCompleted ? 0 : 1;
  } catch (const fb::InputError& e) {
    std::fprintf(stderr, "use_forcebench: %s\n", e.what());
    return 2;
  }
}
