// The local sweep backend's scaling and its own cost per task (issue 9):
//   build/bench/sweep_bench
// BM_SweepScaling runs the same 8 paper-sim slider tasks (AHI on the plane, 5 s each) in this
// process (Prepare, Simulate, WriteResult: what `forcebench run` does), then through the
// worker pool with 1 and 2 workers. Counters: tasks per second at -j 1 and -j 2 and their
// ratio (target on a 2-core machine: >= 1.9); runner_overhead_pct, the sweep runner's own
// cost per task at -j 1 (fork, task list, task.json, outcome, log) as a share of the
// in-process run's wall time (target: < 5 %); sim_share_pct, the simulation loop's share of
// the in-process run (the rest is building the plant and writing the result folder).
// Only meaningful on an otherwise idle machine.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "runner/run.h"
#include "runner/schema.h"
#include "sweep/expand.h"
#include "sweep/pool.h"
#include "sweep/task_store.h"

namespace {

using json = nlohmann::json;

fb::SweepSpec Spec() {
  const json j = {{"schema_version", 1},
                  {"name", "bench"},
                  {"base",
                   {{{"file", std::string(FB_SOURCE_DIR) + "/scenarios/paper-sim/plane.json"},
                     {"only", {"*-ahi-0.05"}}}}},
                  {"axes",
                   {{{"pointer", "/control/controller/sigma"},
                     {"range", {{"from", 0.01}, {"to", 0.08}, {"steps", 8}}}}}}};
  return fb::LoadSweepJson(j, "bench.json");
}

// Wall seconds of one pass over every task with the given worker count.
double Pass(const fb::SweepFolder& f, const std::vector<fb::SweepTask>& tasks, int jobs) {
  fb::PoolOptions opt;
  opt.jobs = jobs;
  opt.force = true;
  opt.quiet = true;
  const auto t0 = std::chrono::steady_clock::now();
  fb::RunLocalPool(f, tasks, opt);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double SimulationSeconds(const fb::SweepFolder& f, const std::vector<fb::SweepTask>& tasks) {
  double s = 0.0;
  for (const fb::SweepTask& t : tasks) {
    std::ifstream in(f.TaskDir(t) + "/metrics.json");
    std::stringstream ss;
    ss << in.rdbuf();
    s += json::parse(ss.str())["timing"]["wall_time_s"].get<double>();
  }
  return s;
}

// Wall seconds of running every task in this process, as `forcebench run` would.
double InProcess(const fb::SweepFolder& f, const std::vector<fb::SweepTask>& tasks) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const fb::SweepTask& t : tasks) {
    const fb::Scenario s = fb::LoadScenarioJson(json::parse(t.scenario.dump()), "bench").at(0);
    fb::RunOptions opt;
    opt.out_dir = f.Path("inprocess");
    fb::RunScenario(s, opt);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_SweepScaling(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "forcebench-bench-sweep";
  std::filesystem::remove_all(dir);
  const fb::SweepSpec spec = Spec();
  const std::vector<fb::SweepTask> tasks = fb::ExpandSweep(spec);
  const fb::SweepFolder f{(dir / spec.name).string()};
  fb::WriteTaskList(f, spec, tasks);
  const double n = static_cast<double>(tasks.size());
  double in = 0, j1 = 0, j2 = 0, sim = 0;
  for (auto _ : state) {
    in += InProcess(f, tasks);
    j1 += Pass(f, tasks, 1);
    sim += SimulationSeconds(f, tasks);
    j2 += Pass(f, tasks, 2);
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["run_wall_ms"] = 1e3 * in / (n * it);
  state.counters["sim_share_pct"] = 100.0 * sim / in;
  state.counters["tasks_per_s_j1"] = n * it / j1;
  state.counters["tasks_per_s_j2"] = n * it / j2;
  state.counters["speedup_j2"] = j1 / j2;
  state.counters["runner_overhead_ms"] = 1e3 * (j1 - in) / (n * it);
  state.counters["runner_overhead_pct"] = 100.0 * (j1 - in) / in;
}
BENCHMARK(BM_SweepScaling)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
