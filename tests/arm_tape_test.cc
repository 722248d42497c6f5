// The steel tape under the 2-DOF arm (src/plant/tape/tape_workpiece.h): the arm pressing statically
// on the tape measures beam theory's stiffness at the contact point, runs start from the gravity
// rest pose, the stage carries the spring base, and paths off the tape are load errors naming
// their JSON path. Every test fails on any MuJoCo warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/errors.h"
#include "plant/arm/arm_plant.h"
#include "plant/mujoco/mujoco_guard.h"
#include "plant/registry.h"
#include "plant/tape/beam_theory.h"
#include "plant/tape/tape_workpiece.h"
#include "support/mujoco_test.h"
#include "support/suite.h"

namespace fb {
namespace {

class ArmTapeTest : public test::MujocoTest {};

constexpr double kStiffnessTolerance = 0.02;  // relative, against beam theory

void ExpectNoMujocoWarnings(const mjData* d) {
  const std::vector<std::string> w = TakeMujocoWarnings();
  EXPECT_TRUE(w.empty()) << w.size() << " MuJoCo warnings, the first: " << w.front();
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d->warning[i].number, 0) << "warning " << i;
}

Scenario TapeScenario(const std::string& support, std::vector<std::string> sets = {}) {
  return test::Load("scenarios/paper-exp/" + support + ".json", sets, {"*-hi"}).at(0);
}

struct Arm {
  std::unique_ptr<ArmPlant> plant;
  const TapeWorkpiece* tape = nullptr;
  Tick k = 0;

  explicit Arm(const Scenario& s) {
    auto wp = std::make_unique<TapeWorkpiece>(s);
    tape = wp.get();
    plant = std::make_unique<ArmPlant>(s, std::move(wp));
    plant->Reset();
  }
  double Extra(const std::string& name) const {
    const auto& names = plant->ExtraNames();
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return plant->Extras()[it - names.begin()];
  }
  // Moves the command linearly to (x, z) over ramp ticks, then holds it for hold ticks.
  void MoveAndHold(double x, double z_from, double z_to, int ramp, int hold) {
    for (int i = 1; i <= ramp + hold; ++i, ++k) {
      const double z = z_from + (z_to - z_from) * std::min(1.0, static_cast<double>(i) / ramp);
      const AdvanceResult r = plant->Advance(k, x, z, PathState{x, 0.0});
      ASSERT_TRUE(r.ok) << r.reason;
    }
  }
};

struct Press {
  double f_N, surface_z_m, roller_z_m;
};

// Presses the roller at x to the depths that give about 1.5 N and 4.5 N on the beam-theory
// stiffness k (the paper's f_d = 3 N lies between), each held for 1.5 s after a 0.5 s ramp.
// Statics are linear, so the differences between the two presses remove the gravity sag.
void MeasureStiffness(const std::string& support, double x, const char* what) {
  const Scenario s = TapeScenario(
      support, {"/task/path_start_x_m=" + std::to_string(x), "/task/path_speed_m_per_s=0"});
  Arm arm(s);
  const double k_theory = arm.tape->BeamStiffness(x);
  const double z_surface = arm.plant->InitialZ() - s.task.initial_gap_m;
  EXPECT_NEAR(z_surface, arm.tape->RestSurfaceZ(x), 1e-12);
  Press p[2];
  double z_from = arm.plant->InitialZ();
  for (int i = 0; i < 2; ++i) {
    const double z = z_surface - (i == 0 ? 1.5 : 4.5) / k_theory;
    arm.MoveAndHold(x, z_from, z, 125, 375);
    z_from = z;
    p[i] = {arm.plant->Read().f_true_N, arm.Extra("tape_surface_z_m"), arm.plant->Read().z_m};
  }
  const double df = p[1].f_N - p[0].f_N;
  const double k_tape = df / (p[0].surface_z_m - p[1].surface_z_m);
  const double k_tool = df / (p[0].roller_z_m - p[1].roller_z_m);
  std::printf(
      "[arm-tape] %-34s F = %.3f / %.3f N; k at the tape %.2f N/m (%+.3f %%), at the roller "
      "%.2f N/m (%+.3f %%); theory %.2f N/m\n",
      what, p[0].f_N, p[1].f_N, k_tape, 100 * (k_tape / k_theory - 1), k_tool,
      100 * (k_tool / k_theory - 1), k_theory);
  EXPECT_GT(p[0].f_N, 1.0);
  EXPECT_NEAR(k_tape, k_theory, kStiffnessTolerance * k_theory) << what;
  EXPECT_NEAR(k_tool, k_theory, kStiffnessTolerance * k_theory) << what;
  ExpectNoMujocoWarnings(arm.plant->data());
}

TEST_F(ArmTapeTest, PressingTheClampedTapeAtMidspanMeasures192EIOverL3) {
  const TapeParams p;
  const double k = beam::ClampedClamped(p.BendingStiffness_N_m2(), p.length_m, p.length_m / 2);
  EXPECT_NEAR(k, 512.0, 1e-9);
  // The suite's tape is centred on x = 0, the start of the path.
  MeasureStiffness("clamped", 0.0, "clamped-clamped, midspan");
}

TEST_F(ArmTapeTest, PressingTheClampedTapeOffCentreMeasures3EIL3OverA3B3) {
  // x = 0.1 m: a = 0.35 m from the near clamp, b = 0.15 m (864 N/m); inside the tracking path.
  MeasureStiffness("clamped", 0.1, "clamped-clamped, a = 0.35 m");
}

TEST_F(ArmTapeTest, PressingTheElasticTapeMeasuresTheSpringPropedBeam) {
  // Near end clamped, far end on the suite's 300 N/m spring: 267.7 N/m at midspan.
  MeasureStiffness("elastic", 0.0, "clamped + 300 N/m spring, midspan");
}

// A run starts from the tape's static shape under gravity: the surface sags by q L⁴ / (384 EI)
// at midspan (0.75 mm) and stays there while the arm waits in the air.
TEST_F(ArmTapeTest, RunsStartFromTheGravityRestPose) {
  const Scenario s = TapeScenario("clamped");
  Arm arm(s);
  const TapeParams& p = arm.tape->params();
  const double q = p.MassPerLength_kg_per_m() * 9.81;
  const double sag = q * std::pow(p.length_m, 4) / (384.0 * p.BendingStiffness_N_m2());
  const double z0 = arm.Extra("tape_surface_z_m");
  std::printf("[arm-tape] midspan sag at reset %.4f mm, theory %.4f mm\n", 1e3 * (p.top_z_m - z0),
              1e3 * sag);
  EXPECT_NEAR(p.top_z_m - z0, sag, kStiffnessTolerance * sag);
  EXPECT_NEAR(arm.Extra("tape_deflection_m"), 0.0, 1e-3 * sag);
  EXPECT_EQ(arm.plant->Read().f_true_N, 0.0);
  const double z_air = arm.plant->InitialZ();
  arm.MoveAndHold(0.0, z_air, z_air, 1, 250);
  double drift = std::fabs(arm.Extra("tape_surface_z_m") - z0);
  EXPECT_LT(drift, 0.01 * sag) << "the tape moved " << drift << " m in 1 s";
  EXPECT_EQ(arm.plant->Read().f_true_N, 0.0);
  ExpectNoMujocoWarnings(arm.plant->data());
}

// moving_elastic: the stage moves the spring base before every physics step; a quarter period
// of the suite's 0.1 Hz sine after it starts, the stage is at +5 mm and the far end has risen
// by h k_s / (k_s + 3EI/L³) (quasi-static: the cantilever and the spring in series).
TEST_F(ArmTapeTest, TheStageCarriesTheSpringBase) {
  const Scenario s = TapeScenario("moving_elastic", {"/workpiece/stage_start_s=0"});
  Arm arm(s);
  const TapeParams& p = arm.tape->params();
  const double tip0 = arm.Extra("tape_far_end_z_m");
  EXPECT_EQ(arm.Extra("stage_z_m"), 0.0);
  const double z_air = arm.plant->InitialZ();
  arm.MoveAndHold(0.0, z_air, z_air, 1, 624);  // to t = 2.5 s
  const double h = p.stage.HeightAt(2.5);
  EXPECT_NEAR(h, p.stage.amplitude_m, 1e-12);
  EXPECT_NEAR(arm.Extra("stage_z_m"), p.stage.HeightAt(2.5 - s.timestep_s()), 1e-9);
  const double ks = p.support_stiffness_N_per_m;
  const double kc = beam::Cantilever(p.BendingStiffness_N_m2(), p.length_m, p.length_m);
  const double rise = arm.Extra("tape_far_end_z_m") - tip0, theory = h * ks / (ks + kc);
  std::printf("[arm-tape] far end rise %.4f mm with the stage at %.4f mm, theory %.4f mm\n",
              1e3 * rise, 1e3 * h, 1e3 * theory);
  EXPECT_NEAR(rise, theory, 0.02 * theory);
  ExpectNoMujocoWarnings(arm.plant->data());
}

// The reach band: the rest surface and below it the beam-theory deflection under the force
// plus, for moving_elastic, the stage amplitude.
TEST_F(ArmTapeTest, SurfaceBandBoundsTheDeflection) {
  for (const char* support : {"clamped", "elastic", "moving_elastic"}) {
    Arm arm(TapeScenario(support));
    double lo = 0.0, hi = 0.0;
    arm.tape->SurfaceBand(0.0, 3.0, &lo, &hi);
    const double stage = std::string(support) == "moving_elastic" ? 0.005 : 0.0;
    EXPECT_DOUBLE_EQ(hi, arm.tape->RestSurfaceZ(0.0)) << support;
    EXPECT_NEAR(hi - lo, 3.0 / arm.tape->BeamStiffness(0.0) + stage, 1e-12) << support;
    ExpectNoMujocoWarnings(arm.plant->data());
  }
  Arm arm(TapeScenario("clamped"));
  EXPECT_NEAR(arm.tape->BeamStiffness(0.0), 512.0, 1e-9);
}

TEST_F(ArmTapeTest, APathOffTheTapeIsALoadErrorNamingItsJsonPath) {
  struct Case {
    std::string set, pointer, text;
  };
  // The tape spans x in [-0.25, 0.25] m; the roller (radius 0.02 m) keeps 0.01 m from the ends.
  for (const Case& c :
       {Case{"/task/path_start_x_m=-0.23", "/task/path_start_x_m",
             "the path starts off the tape at x = -0.23 m: the roller must stay on the tape, "
             "within [-0.22, 0.22] m"},
        Case{"/task/path_speed_m_per_s=0.01", "/task/path_speed_m_per_s",
             "runs off the tape at x = 0.3 m"}}) {
    try {
      MakePlant(TapeScenario("clamped", {c.set}));
      ADD_FAILURE() << c.set << " was accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      std::printf("%s -> %s\n", c.set.c_str(), msg.c_str());
      EXPECT_NE(msg.find("clamped.json: " + c.pointer + ": "), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.text), std::string::npos) << msg;
    }
  }
}

TEST_F(ArmTapeTest, ContactTimeConstantBelowThreeTimestepsIsALoadError) {
  try {
    TapeScenario("clamped", {"/workpiece/contact_timeconst_s=0.0025"});  // at a 1 ms step
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/workpiece/contact_timeconst_s: 0.0025 is below 3 * timestep_s = 0.003 "
                       "(at 2 timesteps the roller's contact chatters"),
              std::string::npos)
        << msg;
  }
}

TEST_F(ArmTapeTest, FarClampTimeConstantIsCheckedOnlyWhereTheTapeIsClamped) {
  const std::vector<std::string> sets = {"/physics/timestep_s=0.002",
                                         "/workpiece/contact_timeconst_s=0.006",
                                         "/control/command_delay_s=0.002"};
  EXPECT_NO_THROW(TapeScenario("elastic", sets));  // clamp_timeconst_s 0.002 < 2 dt, unused
  try {
    TapeScenario("clamped", sets);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/workpiece/clamp_timeconst_s: 0.002 is below 2 * timestep_s = 0.004"),
              std::string::npos)
        << msg;
  }
}

// The timestep check for the tape: the paper-exp suite's 1 ms step against 0.5 ms, over the
// contact phase and 5 s of tracking, for the runs the step could move most (HI, AHI with the
// larger σ, DAHI). Tolerances: overshoot within 0.5 percentage point, tracking RMSE within
// 3 % + 0.0005 N.
TEST_F(ArmTapeTest, HalvingTheTimestepKeepsTheHeadlineMetrics) {
  const std::vector<std::string> shorter = {"/task/duration_s=25"};
  std::vector<std::string> finer = shorter;
  finer.push_back("/physics/timestep_s=0.0005");
  for (const char* support : {"clamped", "elastic"}) {
    const std::string file = std::string("scenarios/paper-exp/") + support + ".json";
    const std::vector<std::string> runs = {"*-hi", "*-ahi-0.03", "*-dahi-exp"};
    const auto coarse = test::RunAll(test::Load(file, shorter, runs));
    const auto fine = test::RunAll(test::Load(file, finer, runs));
    ASSERT_EQ(coarse.size(), 3u);
    for (const auto& [name, r] : coarse)
      EXPECT_NE(r.model_xml.find("timestep=\"0.001\""), std::string::npos) << name;
    test::ExpectSameHeadlineMetrics(coarse, fine, 0.5, 0.03, 0.0005);
  }
}

}  // namespace
}  // namespace fb
