// The slider plant in MuJoCo: measured stiffness against k_e, timestep convergence, no MuJoCo
// warnings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "plant/mujoco/mujoco_guard.h"
#include "support/mujoco_test.h"
#include "support/suite.h"

namespace fb {
namespace {

class SliderPlantTest : public test::MujocoTest {};

struct Equilibrium {
  double f_N, plate_z_m, tool_z_m;
};

// Presses statically with HI at force f_d on a constant-stiffness plane and returns the state at
// the end (3 s, no tracking, ideal sensor).
Equilibrium Press(double f_d, double k_e) {
  const auto s = test::Load("scenarios/paper-sim/plane.json",
                            {"/task/force_N=" + std::to_string(f_d), "/task/duration_s=3",
                             "/task/tracking_start_s=3", "/sensor/noise_std_N=0",
                             "/sensor/resolution_N=0", "/workpiece/stiffness_amplitude_N_per_m=0",
                             "/workpiece/stiffness_N_per_m=" + std::to_string(k_e)},
                            {"*-hi"});
  const RunResult r = test::RunAll(s).begin()->second;
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  const size_t last = r.series.rows() - 1;
  return {r.series.At(last, r.series.Index("f_true_N")),
          r.series.At(last, r.series.Index("plate_z_m")), r.series.At(last, r.series.Index("z_m"))};
}

TEST_F(SliderPlantTest, MeasuredStiffnessIsKeWithinOnePercent) {
  for (double k_e : {4000.0, 20000.0}) {
    const Equilibrium a = Press(10.0, k_e), b = Press(40.0, k_e);
    EXPECT_NEAR(a.f_N, 10.0, 1e-3);
    EXPECT_NEAR(b.f_N, 40.0, 1e-3);
    // The plate's own spring, and the tool's displacement (which adds the contact compliance).
    const double k_plate = -(b.f_N - a.f_N) / (b.plate_z_m - a.plate_z_m);
    const double k_tool = -(b.f_N - a.f_N) / (b.tool_z_m - a.tool_z_m);
    std::printf(
        "k_e = %.0f N/m: measured at the plate %.2f N/m (%.3f %%), at the tool %.2f N/m "
        "(%.3f %%)\n",
        k_e, k_plate, 100 * (k_plate / k_e - 1), k_tool, 100 * (k_tool / k_e - 1));
    EXPECT_NEAR(k_plate, k_e, 0.01 * k_e);
    EXPECT_NEAR(k_tool, k_e, 0.01 * k_e);
  }
}

// Halving the physics timestep changes the headline metrics by less than the stated tolerance:
// overshoot by < 1 percentage point, tracking RMSE by < 3 % (+ 0.001 N).
TEST_F(SliderPlantTest, HalvingTheTimestepKeepsTheHeadlineMetrics) {
  for (const char* surface : {"plane", "slope", "sine"}) {
    const std::string file = std::string("scenarios/paper-sim/") + surface + ".json";
    const auto coarse = test::RunAll(test::Load(file));
    const auto fine = test::RunAll(test::Load(file, {"/physics/timestep_s=0.00025"}));
    test::ExpectSameHeadlineMetrics(coarse, fine, 1.0, 0.03, 0.001);
  }
}

}  // namespace
}  // namespace fb
