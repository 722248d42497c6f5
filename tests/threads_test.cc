// Runs are safe to call from several threads at once: different plants run on 4 threads,
// round after round, give byte for byte the series, metrics (timing aside), model.xml and
// MuJoCo warnings of the same runs made one after the other, while a fifth thread makes MuJoCo
// warn over and over: each thread sees only its own warnings.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "plant/mujoco/mujoco_guard.h"
#include "runner/run.h"
#include "support/suite.h"
#include "support/test_support.h"

namespace fb {
namespace {

using nlohmann::json;

const char* const kBall = R"(<mujoco><worldbody><body><freejoint/>
  <geom type="sphere" size="0.1" mass="1"/></body></worldbody></mujoco>)";

// What a run must reproduce, as text.
struct Outputs {
  std::string series, metrics, model_xml, warnings;
};

std::string ResultFile(const RunResult& r, const std::string& name) {
  return test::ReadFile(r.dir + "/" + name);
}

// metrics.json without its timing block (wall time, steps per second, real-time factor).
std::string MetricsWithoutTiming(const RunResult& r) {
  json m = json::parse(ResultFile(r, "metrics.json"));
  m.erase("timing");
  return m.dump(2);
}

// run.log from the MuJoCo warnings on: this run's own warnings, count and text.
std::string Warnings(const RunResult& r) {
  const std::string log = ResultFile(r, "run.log");
  const std::size_t at = log.find("MuJoCo warnings:");
  return at == std::string::npos ? "(none listed)" : log.substr(at);
}

Outputs RunAndRead(const Scenario& s, const std::string& out_dir) {
  RunOptions opt;
  opt.out_dir = out_dir;
  const RunResult r = RunScenario(s, opt);
  return {ResultFile(r, "timeseries.csv"), MetricsWithoutTiming(r), ResultFile(r, "model.xml"),
          Warnings(r)};
}

// Four different plants, short: the slider, the arm on the spring plate, the arm on the
// clamped tape, and a slider whose servo is too stiff for the timestep, which diverges.
std::vector<Scenario> Scenarios() {
  std::vector<Scenario> s;
  s.push_back(
      test::Load("scenarios/paper-sim/sine.json", {"/task/duration_s=1.2"}, {"*-dahi-exp"})[0]);
  s.push_back(test::Load("scenarios/arm-sim/plane.json", {"/task/duration_s=1.2"}, {"*-hi"})[0]);
  s.push_back(test::Load(
      "scenarios/paper-exp/clamped.json",
      {"/task/duration_s=1.2", "/task/tracking_start_s=1", "/metrics/settling_allowance_s=0.1"},
      {"*-ahi-0.03"})[0]);
  s.push_back(test::Load("scenarios/paper-sim/plane.json",
                         {"/task/duration_s=1.2", "/plant/servo_frequency_Hz=1000"}, {"*-hi"})[0]);
  return s;
}

TEST(Threads, FourPlantsOnFourThreadsGiveTheSerialBytes) {
  const std::vector<Scenario> scenarios = Scenarios();
  const std::string root = test::TempDir("threads");
  std::vector<Outputs> serial;
  for (const Scenario& s : scenarios) serial.push_back(RunAndRead(s, root + "/serial"));
  for (const Outputs& o : serial) ASSERT_EQ(o.warnings, "MuJoCo warnings: 0\n");
  ASSERT_NE(serial[1].model_xml, serial[2].model_xml);

  for (int round = 0; round < 3; ++round) {
    std::vector<Outputs> parallel(scenarios.size());
    std::vector<std::string> errors(scenarios.size());
    // The fifth thread: a ball with a NaN velocity, reset after every warning.
    constexpr int kWarnings = 200;
    std::size_t warned = 0;
    std::thread noisy([&warned] {
      mjModel* m = LoadModelFromString(kBall, "ball.xml");
      mjData* d = MakeData(m, "ball.xml");
      std::string err;
      TakeMujocoWarnings();
      for (int i = 0; i < kWarnings; ++i) {
        ResetData(m, d, "ball.xml");
        d->qvel[0] = NAN;
        GuardedStep(m, d, &err);
      }
      warned = TakeMujocoWarnings().size();
      mj_deleteData(d);
      mj_deleteModel(m);
    });
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < scenarios.size(); ++i)
      threads.emplace_back([&, i] {
        try {
          parallel[i] = RunAndRead(
              scenarios[i], root + "/round" + std::to_string(round) + "-" + std::to_string(i));
        } catch (const std::exception& e) {
          errors[i] = e.what();
        }
      });
    for (std::thread& t : threads) t.join();
    noisy.join();
    EXPECT_EQ(warned, static_cast<std::size_t>(kWarnings));
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      SCOPED_TRACE(scenarios[i].name + ", round " + std::to_string(round));
      ASSERT_EQ(errors[i], "");
      EXPECT_TRUE(parallel[i].series == serial[i].series) << "timeseries.csv differs";
      EXPECT_EQ(parallel[i].metrics, serial[i].metrics);
      EXPECT_TRUE(parallel[i].model_xml == serial[i].model_xml) << "model.xml differs";
      EXPECT_EQ(parallel[i].warnings, serial[i].warnings);
    }
  }
}

}  // namespace
}  // namespace fb
