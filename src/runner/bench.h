// forcebench bench: what the harness costs over MuJoCo alone. For one scenario it runs the
// harness's loop (sensor, controller, servo, guards, series) and a raw loop that only calls
// mj_step on the same compiled model, from the same initial state, with what the harness
// stepped with at every physics step (StepInputs: ctrl, applied forces, mocap, the solver's warm
// start, the model values the workpiece changes), in interleaved rounds; the ratio of their times
// is the harness's overhead.
#pragma once

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "plant/mujoco/mujoco_plant.h"
#include "scenario/scenario.h"

namespace fb {

// The median of v (the mean of the two middle values when v has an even size); NaN when empty.
double Median(std::vector<double> v);

struct BenchOptions {
  int rounds = 5;  // timed rounds, each one harness loop and one raw loop
};

// One loop's time [s]: wall clock and its thread's CPU time.
struct LoopTime {
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

struct BenchRun {
  std::string name;    // the run
  std::string plant;   // "arm + tape"
  double sim_s = 0.0;  // simulated time of one loop
  long long steps = 0;
  std::vector<LoopTime> harness, raw;  // one per round
  // The raw replay of the untimed recording round against the harness's final state:
  // max |Δqpos|; zero when the raw loop simulated exactly what the harness did.
  double replay_max_abs_dqpos = 0.0;
  // Peak RSS [MB, 10^6 bytes] of a separate `forcebench run` of it without key frames (-1: not
  // measured).
  double peak_rss_mb = -1.0;

  // The harness/raw CPU-time ratio of each round; min and median.
  std::vector<double> Ratios() const;
  double RatioMin() const;
  double RatioMedian() const;
  double HarnessMedianCpu_s() const;
  double RawMedianCpu_s() const;
};

// A benchmarked run that did not complete (diverged, interrupted, invalid output).
class BenchRunFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Benchmarks s (Prepare'd afresh for every round; nothing is written). Throws InputError as
// Prepare does, and BenchRunFailed when the harness does not complete the run.
BenchRun BenchScenario(const Scenario& s, const BenchOptions& o);

// The raw loop: mj_step on a copy of m from start, applying record i (StepInputs::Apply) before
// step i. Writes the final qpos into *qpos when not null. Throws MujocoError on a MuJoCo error.
LoopTime RawLoop(const mjModel* m, const mjData* start, const StepInputs& layout,
                 const std::vector<mjtNum>& records, std::vector<mjtNum>* qpos = nullptr);

// The results in Google Benchmark's JSON layout: "context" (date, host, CPUs, load, build,
// versions) and "benchmarks" (per run and round a harness and a raw iteration entry, their
// median and min aggregates, and a ratio entry with ratio_min, ratio_median, peak RSS, and the
// median harness/raw ratio of wall and of CPU time as its real_time and cpu_time).
nlohmann::ordered_json BenchJson(const std::vector<BenchRun>& runs, const BenchOptions& o);
// The console table: one line per run.
std::string BenchTable(const std::vector<BenchRun>& runs);

}  // namespace fb
