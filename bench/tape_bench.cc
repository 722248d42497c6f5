// What the tape's discretisation and step cost:
//   build/bench/tape_bench [--benchmark_filter=clamped]
// Each round simulates the paper's experiment run exp-<support>-dahi-exp (the arm on the tape,
// 4 s: 2 s of contact, 2 s of tracking, the stage moving from 1 s) once per variant, in a
// rotating order, through Prepare and Simulate: what `forcebench run` does short of writing
// files. The variants:
//   uniform40   hinge_weights uniform, N = 40, 0.5 ms step, contact 2 ms, no command delay: the
//               plain Hencky chain, the reference the other variants are divided by
//   gregory40   gregory, N = 40, 0.5 ms, contact 3 ms, no delay: the shipped tape at the
//               simulation suites' step and loop
//   shipped     gregory, N = 40, 1 ms, contact 3 ms, 1 ms command delay: the paper-exp suite as
//               shipped
//   simpson24   simpson, N = 24, armature 6e-5, 0.5 ms, contact 3 ms, no delay: the beam cases
//               at a smaller N, with a larger tracking ripple
// Counters: <variant>_cpu_ms_per_sim_s, the median over the rounds of this thread's CPU time
// per simulated second, and <variant>_over_uniform40_min / _median, the ratio of each round.
// CPU time of the calling thread, so a busy machine disturbs the ratios little; for
// instruction counts run `forcebench bench` under valgrind --tool=callgrind.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "runner/bench.h"
#include "runner/run.h"
#include "runner/schema.h"

namespace {

constexpr double kDuration_s = 4.0;

struct Variant {
  const char* name;
  const char* weights;
  int segments;
  double armature;
  double timestep_s;
  double contact_timeconst_s;
  double command_delay_s;
};
constexpr Variant kVariants[] = {{"uniform40", "uniform", 40, 1e-4, 0.0005, 0.002, 0.0},
                                 {"gregory40", "gregory", 40, 1e-4, 0.0005, 0.003, 0.0},
                                 {"shipped", "gregory", 40, 1e-4, 0.001, 0.003, 0.001},
                                 {"simpson24", "simpson", 24, 6e-5, 0.0005, 0.003, 0.0}};
constexpr int kNumVariants = sizeof(kVariants) / sizeof(kVariants[0]);

fb::Scenario Load(const std::string& support, const Variant& v) {
  std::vector<fb::Override> o = {
      fb::ParseOverride("/task/duration_s=" + std::to_string(kDuration_s)),
      fb::ParseOverride("/task/tracking_start_s=2"),
      fb::ParseOverride("/outputs/key_frames=false"),
      fb::ParseOverride(std::string("/workpiece/hinge_weights=") + v.weights),
      fb::ParseOverride("/workpiece/segments=" + std::to_string(v.segments)),
      fb::ParseOverride("/workpiece/hinge_armature_kg_m2=" + std::to_string(v.armature)),
      fb::ParseOverride("/physics/timestep_s=" + std::to_string(v.timestep_s)),
      fb::ParseOverride("/workpiece/contact_timeconst_s=" + std::to_string(v.contact_timeconst_s)),
      fb::ParseOverride("/control/command_delay_s=" + std::to_string(v.command_delay_s))};
  if (support == "moving_elastic") o.push_back(fb::ParseOverride("/workpiece/stage_start_s=1"));
  const std::string file = std::string(FB_SOURCE_DIR) + "/scenarios/paper-exp/" + support + ".json";
  return fb::LoadScenarioFile(file, o, {"exp-*-dahi-exp"}).at(0);
}

// CPU seconds of one simulated second of s.
double Cost(const fb::Scenario& s) {
  fb::PreparedRun p = fb::Prepare(s);
  fb::RunOptions opt;
  opt.write = false;
  const double t0 = fb::ThreadCpuSeconds();
  const fb::RunResult r = fb::Simulate(p, opt);
  const double cpu = fb::ThreadCpuSeconds() - t0;
  benchmark::DoNotOptimize(r);
  return cpu / kDuration_s;
}

void BM_TapeModelCost(benchmark::State& state, const std::string& support) {
  std::vector<fb::Scenario> scenarios;
  for (const Variant& v : kVariants) scenarios.push_back(Load(support, v));
  std::vector<std::vector<double>> cost(kNumVariants);
  int round = 0;
  for (auto _ : state) {
    for (int k = 0; k < kNumVariants; ++k) {
      const int i = (k + round) % kNumVariants;
      cost[i].push_back(Cost(scenarios[i]));
    }
    ++round;
  }
  for (int i = 0; i < kNumVariants; ++i) {
    const std::string name = kVariants[i].name;
    state.counters[name + "_cpu_ms_per_sim_s"] = 1e3 * fb::Median(cost[i]);
    if (i == 0) continue;
    std::vector<double> ratio;
    for (size_t r = 0; r < cost[i].size(); ++r) ratio.push_back(cost[i][r] / cost[0][r]);
    state.counters[name + "_over_uniform40_min"] = *std::min_element(ratio.begin(), ratio.end());
    state.counters[name + "_over_uniform40_median"] = fb::Median(ratio);
  }
}

BENCHMARK_CAPTURE(BM_TapeModelCost, clamped, std::string("clamped"))
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TapeModelCost, elastic, std::string("elastic"))
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TapeModelCost, moving_elastic, std::string("moving_elastic"))
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
