// The harness's physics loop and forcebench bench (runner/bench.h): reusing the forward pass
// that read t_k changes no bit of a run, and the bench's raw mj_step loop replays exactly the
// run the harness simulated, on every kind of plant and workpiece.
#include "runner/bench.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plant/mujoco/mujoco_plant.h"
#include "runner/run.h"
#include "support/suite.h"
#include "support/test_support.h"

namespace fb {
namespace {

using nlohmann::json;

// One run of each kind of first step: the spring plate changes passive-force inputs
// (mjSTAGE_VEL), the clamped tape only ctrl (mjSTAGE_ACC), the moving stage a mocap body, which
// Workpiece::BeforeRead has already put at t_k (so mjSTAGE_ACC too); the arm on the sine plate
// has the most contacts.
std::vector<Scenario> Cases() {
  std::vector<Scenario> s;
  s.push_back(test::Load("scenarios/paper-sim/sine.json",
                         {"/task/duration_s=0.6", "/task/tracking_start_s=0.3"},
                         {"*-dahi-exp"})[0]);
  s.push_back(test::Load("scenarios/arm-sim/sine.json",
                         {"/task/duration_s=0.6", "/task/tracking_start_s=0.3"}, {"*-hi"})[0]);
  const std::vector<std::string> tape = {"/task/duration_s=0.6", "/task/tracking_start_s=0.3",
                                         "/metrics/settling_allowance_s=0.1"};
  s.push_back(test::Load("scenarios/paper-exp/clamped.json", tape, {"*-ahi-0.03"})[0]);
  // The stage moves from 0.1 s on (the suite's starts at 20 s).
  std::vector<std::string> moving = tape;
  moving.push_back("/workpiece/stage_start_s=0.1");
  s.push_back(test::Load("scenarios/paper-exp/moving_elastic.json", moving, {"*-dahi-exp"})[0]);
  // A command delay: the servo's update for a tick's first step comes before the reading, and
  // that step reuses the reading's whole forward pass; one step on the plate (whose passive
  // inputs BeforeStep sets), two on the arm's sine plate, one on the moving tape.
  s.push_back(test::Load(
      "scenarios/paper-sim/plane.json",
      {"/task/duration_s=0.6", "/task/tracking_start_s=0.3", "/control/command_delay_s=0.0005"},
      {"*-ahi-0.05"})[0]);
  s.push_back(test::Load(
      "scenarios/arm-sim/sine.json",
      {"/task/duration_s=0.6", "/task/tracking_start_s=0.3", "/control/command_delay_s=0.001"},
      {"*-dahi-recip"})[0]);
  moving.push_back("/control/command_delay_s=0.001");
  s.push_back(test::Load("scenarios/paper-exp/moving_elastic.json", moving, {"*-dahi-exp"})[0]);
  // The implicit integrator, whose step is mj_step's whatever the reuse: the first step still
  // starts from the warm start the reading found.
  s.push_back(test::Load("scenarios/paper-sim/plane.json",
                         {"/task/duration_s=0.6", "/task/tracking_start_s=0.3",
                          "/control/command_delay_s=0.0005", "/physics/integrator=implicit"},
                         {"*-dahi-exp"})[0]);
  return s;
}

RunResult Simulated(const Scenario& s, bool reuse_forward) {
  PreparedRun p = Prepare(s);
  auto* plant = dynamic_cast<MujocoPlant*>(&p.plant());
  EXPECT_NE(plant, nullptr);
  if (plant) plant->set_reuse_forward(reuse_forward);
  RunOptions opt;
  opt.write = false;
  opt.key_frames = false;
  return Simulate(p, opt);
}

TEST(StepLoop, ReusingTheForwardPassAtTkChangesNoBit) {
  for (const Scenario& s : Cases()) {
    SCOPED_TRACE(s.name + ", command delay " + std::to_string(s.control.command_delay_s) + " s");
    const RunResult plain = Simulated(s, false), reused = Simulated(s, true);
    ASSERT_EQ(plain.outcome, Outcome::kCompleted) << plain.reason;
    ASSERT_EQ(reused.outcome, Outcome::kCompleted) << reused.reason;
    ASSERT_EQ(plain.series.rows(), reused.series.rows());
    ASSERT_EQ(plain.series.cols(), reused.series.cols());
    std::size_t differing = 0;
    for (std::size_t r = 0; r < plain.series.rows(); ++r)
      for (std::size_t c = 0; c < plain.series.cols(); ++c) {
        const double a = plain.series.At(r, c), b = reused.series.At(r, c);
        differing += std::memcmp(&a, &b, sizeof(double)) != 0;
      }
    EXPECT_EQ(differing, 0u) << "values that differ in any bit";
    EXPECT_GT(plain.series.rows(), 100u);
  }
}

// A command delay is physics, not bookkeeping: half a millisecond moves every run on the
// slider's stiff plate, the impact most, here held within 1 point of overshoot and 2 % + 0.1 mN
// of RMSE.
TEST(StepLoop, AOneStepCommandDelayMovesThePlaneRunsLittle) {
  const auto at_once = test::RunAll(test::Load("scenarios/paper-sim/plane.json"));
  const auto delayed = test::RunAll(
      test::Load("scenarios/paper-sim/plane.json", {"/control/command_delay_s=0.0005"}));
  ASSERT_EQ(at_once.size(), 6u);
  ASSERT_EQ(delayed.size(), 6u);
  test::ExpectSameHeadlineMetrics(at_once, delayed, 1.0, 0.02, 0.0001);
  const std::string rmse = "/force_true/tracking/rmse_N";
  for (const auto& [name, r] : at_once)
    EXPECT_NE(test::Metric(r, rmse), test::Metric(delayed.at(name), rmse)) << name;
}

TEST(Bench, TheRawLoopReplaysTheHarnessRunExactly) {
  BenchOptions o;
  o.rounds = 2;
  for (const Scenario& s : Cases()) {
    SCOPED_TRACE(s.name + ", command delay " + std::to_string(s.control.command_delay_s) + " s");
    const BenchRun b = BenchScenario(s, o);
    EXPECT_EQ(b.replay_max_abs_dqpos, 0.0);
    // 0.6 s / 4 ms ticks, 8 steps each at 0.5 ms (the plate), 4 at 1 ms (the tape)
    EXPECT_EQ(b.steps, 150 * std::lround(s.period_s() / s.timestep_s()));
    EXPECT_DOUBLE_EQ(b.sim_s, 0.6);
    ASSERT_EQ(b.harness.size(), 2u);
    ASSERT_EQ(b.raw.size(), 2u);
    for (double r : b.Ratios()) EXPECT_GT(r, 0.0);
    EXPECT_LE(b.RatioMin(), b.RatioMedian());
  }
}

TEST(Bench, CliPrintsTheTableAndWritesGoogleBenchmarkJson) {
  const std::string out = test::TempDir("bench") + "/bench.json";
  const auto r = test::RunCli(
      "bench scenarios/paper-sim/plane.json --only '*-hi' --duration 0.4 --set "
      "/task/tracking_start_s=0.2 "
      "--rounds 3 --json '" +
      out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sim-slider-plane-hi"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("harness/raw"), std::string::npos) << r.out;
  const json j = json::parse(test::ReadFile(out));
  for (const char* key : {"date", "host_name", "executable", "num_cpus", "mhz_per_cpu",
                          "cpu_scaling_enabled", "caches", "load_avg", "library_build_type"})
    EXPECT_TRUE(j["context"].contains(key)) << key;
  EXPECT_EQ(j["context"]["mujoco_version"], "2.2.2");
  int iterations = 0, aggregates = 0;
  json ratio;
  for (const json& b : j["benchmarks"]) {
    if (b["run_type"] == "iteration") {
      ++iterations;
      EXPECT_EQ(b["time_unit"], "ms");
      EXPECT_GT(b["cpu_time"].get<double>(), 0.0);
    } else {
      ++aggregates;
      if (b["aggregate_name"] == "ratio") ratio = b;
    }
  }
  EXPECT_EQ(iterations, 2 * 3);  // harness and raw, three rounds
  EXPECT_EQ(aggregates, 2 * 2 + 1);
  ASSERT_FALSE(ratio.is_null());
  EXPECT_EQ(ratio["physics_steps"], 100 * 8);
  EXPECT_EQ(ratio["replay_max_abs_dqpos"], 0.0);
  EXPECT_EQ(ratio["ratios"].size(), 3u);
  // The median ratios in the time fields, which tools comparing two files (compare.py) read.
  EXPECT_EQ(ratio["cpu_time"], ratio["ratio_median"]);
  EXPECT_GT(ratio["real_time"].get<double>(), 0.0);
  EXPECT_EQ(ratio["time_unit"], "ms");
  // Peak RSS of a separate run without key frames: a few MB to a few hundred.
  EXPECT_GT(ratio["peak_rss_mb"].get<double>(), 2.0);
  EXPECT_LT(ratio["peak_rss_mb"].get<double>(), 500.0);
}

// Without scenarios, --only selects among the three default runs.
TEST(Bench, OnlyPicksAmongTheDefaultRuns) {
  const auto r = test::RunCli("bench --only 'sim-slider-*' --rounds 1 --duration 1.5 --no-rss");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sim-slider-plane-dahi-exp"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("sim-arm-sine-dahi-exp"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("exp-clamped-dahi-exp"), std::string::npos) << r.out;
}

TEST(Bench, BadOptionsAreOneLineAndExitTwo) {
  for (const char* args :
       {"bench --rounds 0", "bench --duration -1",
        "bench scenarios/paper-sim/plane.json --only 'nothing-*'",
        "bench --only '*-hi'",  // without scenarios, --only picks among the default runs
        "bench scenarios/paper-sim/plane.json --only '*-hi' --json /nonexistent-folder/b.json",
        "bench scenarios/paper-sim/plane.json --only '*-hi' --json scenarios"}) {
    SCOPED_TRACE(args);
    const auto r = test::RunCli(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace fb
