// The local sweep backend's scaling and its own cost per task:
//   build/bench/sweep_bench
// BM_SweepScaling runs the same 16 paper-sim slider tasks (AHI on the plane, 5 s each, σ on
// 16 points) in this process (Prepare, Simulate, WriteResult: what `forcebench run` does),
// then the way `forcebench sweep` does (expand, validate every task, the worker pool, the
// summary) with 1 and with 2 workers. Counters, per task:
//   run_wall_ms, run_cpu_ms      one in-process run (wall; user + sys CPU)
//   runner_overhead_pct          the runner's own cost at -j 1 beyond the in-process runs, as
//                                a share of their wall time (target: < 5 %)
//   runner_overhead_cpu_pct      the same in CPU time (this process and its workers): what a
//                                shared machine disturbs least
//   validate_cpu_pct             of that: expanding and validating the tasks before the first
//                                runs
//   parent_cpu_pct               of that: the pool parent's own work (fork, outcome, log) and
//                                the summary
//   worker_extra_cpu_pct         of that: the workers beyond the run (fork's copy-on-write,
//                                task.json, exit)
//   tasks_per_s_j1, _j2, speedup_j2  wall-time throughput (target on 2 idle cores: ≥ 1.9)
//   speedup_j2_cpu_bound         the -j 2 speedup the CPU time allows: -j 1's CPU time over
//                                (the workers' CPU time at -j 2 / 2 + the parent's); what an
//                                idle machine can reach at most
//   parent_cpu_j2_ms             the parent's CPU time per task at -j 2, serial with the
//                                workers
// Wall-time counters are only meaningful on an otherwise idle machine; the CPU-time ones
// hold under load (to a few %: shared caches).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "runner/run.h"
#include "runner/schema.h"
#include "sweep/expand.h"
#include "sweep/pool.h"
#include "sweep/summary.h"
#include "sweep/task_store.h"

namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr int kTasks = 16;

fb::SweepSpec Spec() {
  const json j = {{"schema_version", 1},
                  {"name", "bench"},
                  {"base",
                   {{{"file", std::string(FB_SOURCE_DIR) + "/scenarios/paper-sim/plane.json"},
                     {"only", {"*-ahi-0.05"}}}}},
                  {"axes",
                   {{{"pointer", "/control/controller/sigma"},
                     {"range", {{"from", 0.01}, {"to", 0.08}, {"steps", kTasks}}}}}}};
  return fb::LoadSweepJson(j, "bench.json");
}

double Seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; }

// User + sys CPU seconds of this process (RUSAGE_SELF) or of its waited-for workers.
double Cpu(int who) {
  rusage ru{};
  getrusage(who, &ru);
  return Seconds(ru.ru_utime) + Seconds(ru.ru_stime);
}

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Cost {
  double wall = 0, self = 0, children = 0, validate = 0;
  void operator+=(const Cost& o) {
    wall += o.wall;
    self += o.self;
    children += o.children;
    validate += o.validate;
  }
};

// Every task in this process, as `forcebench run` would.
Cost InProcess(const fb::SweepFolder& f, const std::vector<fb::SweepTask>& tasks) {
  Cost c;
  const double self0 = Cpu(RUSAGE_SELF);
  const auto t0 = Clock::now();
  for (const fb::SweepTask& t : tasks) {
    const fb::Scenario s = fb::LoadScenarioJson(json::parse(t.scenario.dump()), "bench").at(0);
    fb::RunOptions opt;
    opt.out_dir = f.Path("inprocess");
    fb::RunScenario(s, opt);
  }
  c.wall = Since(t0);
  c.self = Cpu(RUSAGE_SELF) - self0;
  return c;
}

// The sweep as `forcebench sweep FILE -j jobs --force -q` runs it, after loading the file.
Cost Sweep(const fb::SweepSpec& spec, const fb::SweepFolder& f, int jobs) {
  Cost c;
  const double self0 = Cpu(RUSAGE_SELF), children0 = Cpu(RUSAGE_CHILDREN);
  const auto t0 = Clock::now();
  const std::vector<fb::SweepTask> tasks = fb::ExpandSweep(spec);
  fb::PrepareEveryTask(spec, tasks);
  c.validate = Cpu(RUSAGE_SELF) - self0;
  fb::WriteTaskList(f, spec, tasks);
  fb::PoolOptions opt;
  opt.jobs = jobs;
  opt.force = true;
  opt.quiet = true;
  fb::RunLocalPool(f, tasks, opt);
  fb::WriteSummary(f, spec, fb::CollectRows(f, spec, tasks));
  c.wall = Since(t0);
  c.self = Cpu(RUSAGE_SELF) - self0;
  c.children = Cpu(RUSAGE_CHILDREN) - children0;
  return c;
}

void BM_SweepScaling(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "forcebench-bench-sweep";
  std::filesystem::remove_all(dir);
  const fb::SweepSpec spec = Spec();
  const fb::SweepFolder f{(dir / spec.name).string()};
  const std::vector<fb::SweepTask> tasks = fb::ExpandSweep(spec);
  fb::WriteTaskList(f, spec, tasks);
  (void)fb::BinaryFingerprint();  // hashed once per sweep; not per task
  Cost in, j1, j2;
  for (auto _ : state) {
    in += InProcess(f, tasks);
    j1 += Sweep(spec, f, 1);
    j2 += Sweep(spec, f, 2);
  }
  const double n = static_cast<double>(tasks.size()) * static_cast<double>(state.iterations());
  const double in_cpu = in.self, j1_cpu = j1.self + j1.children;
  state.counters["run_wall_ms"] = 1e3 * in.wall / n;
  state.counters["run_cpu_ms"] = 1e3 * in_cpu / n;
  state.counters["runner_overhead_ms"] = 1e3 * (j1.wall - in.wall) / n;
  state.counters["runner_overhead_pct"] = 100.0 * (j1.wall - in.wall) / in.wall;
  state.counters["runner_overhead_cpu_pct"] = 100.0 * (j1_cpu - in_cpu) / in_cpu;
  state.counters["validate_cpu_pct"] = 100.0 * j1.validate / in_cpu;
  state.counters["parent_cpu_pct"] = 100.0 * (j1.self - j1.validate) / in_cpu;
  state.counters["worker_extra_cpu_pct"] = 100.0 * (j1.children - in_cpu) / in_cpu;
  state.counters["tasks_per_s_j1"] = n / j1.wall;
  state.counters["tasks_per_s_j2"] = n / j2.wall;
  state.counters["speedup_j2"] = j1.wall / j2.wall;
  state.counters["speedup_j2_cpu_bound"] = j1_cpu / (j2.children / 2 + j2.self);
  state.counters["parent_cpu_j2_ms"] = 1e3 * j2.self / n;
}
BENCHMARK(BM_SweepScaling)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
