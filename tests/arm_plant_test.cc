// The 2-DOF arm in MuJoCo (src/plant/arm/arm_plant.h): the analytic model against MuJoCo's, the
// servo's step response, the measured plate stiffness, reach errors by message, the profile
// geometry, and the paper's claims 1-5 on the arm suite scenarios/arm-sim/ beside the slider's.
// Every test fails on any MuJoCo warning.
#include "plant/arm/arm_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "core/errors.h"
#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_guard.h"
#include "plant/registry.h"
#include "plant/spring_plate/spring_plate.h"
#include "plant/tape/tape_model.h"
#include "support/mujoco_test.h"
#include "support/suite.h"
#include "support/test_support.h"

namespace fb {
namespace {

class ArmPlantTest : public test::MujocoTest {};

void ExpectNoMujocoWarnings(const mjData* d) {
  const std::vector<std::string> w = TakeMujocoWarnings();
  EXPECT_TRUE(w.empty()) << w.size() << " MuJoCo warnings, the first: " << w.front();
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d->warning[i].number, 0) << "warning " << i;
}

Scenario ArmScenario(const std::string& surface, std::vector<std::string> sets = {}) {
  return test::Load("scenarios/arm-sim/" + surface + ".json", sets, {"*-hi"}).at(0);
}

std::unique_ptr<ArmPlant> MakeArm(const Scenario& s) {
  return std::make_unique<ArmPlant>(
      s, std::make_unique<SpringPlate>(s, PlateProfile::kShape, ArmPlant::kFloorZ_m));
}

// Holds the command (x, z) for n ticks from tick *k on.
void Hold(ArmPlant* p, Tick* k, int n, double x, double z) {
  for (int i = 0; i < n; ++i, ++*k) {
    const AdvanceResult r = p->Advance(*k, x, z, PathState{x, 0.0});
    ASSERT_TRUE(r.ok) << r.reason;
  }
}

TEST_F(ArmPlantTest, KinematicsAndDynamicsMatchMujoco) {
  const Scenario s = ArmScenario("plane");
  auto plant = MakeArm(s);
  const mjModel* m = plant->model();
  mjData* d = mj_makeData(m);
  const int roller = mj_name2id(m, mjOBJ_GEOM, "roller");
  const ArmGeometry& g = plant->kinematics().geometry();
  EXPECT_DOUBLE_EQ(g.shoulder.x, -0.3);
  EXPECT_DOUBLE_EQ(g.shoulder.z, -0.28);
  EXPECT_DOUBLE_EQ(g.link1_m, 0.4);
  EXPECT_DOUBLE_EQ(g.roller.x, 0.4);
  EXPECT_DOUBLE_EQ(g.roller.z, -0.1);
  EXPECT_DOUBLE_EQ(g.roller_radius_m, 0.02);
  std::vector<mjtNum> M(m->nv * m->nv);
  for (const JointAngles q : {JointAngles{1.5708, -1.5708}, JointAngles{1.2, -1.1}, {0.4, -2.0}}) {
    mj_resetData(m, d);
    d->qpos[plant->qpos_adr(0)] = q.q1;
    d->qpos[plant->qpos_adr(1)] = q.q2;
    mj_forward(m, d);
    const Point2 a = plant->kinematics().RollerAxis(q);
    EXPECT_NEAR(d->geom_xpos[3 * roller], a.x, 1e-12);
    EXPECT_NEAR(d->geom_xpos[3 * roller + 1], 0.0, 1e-12);
    EXPECT_NEAR(d->geom_xpos[3 * roller + 2], a.z, 1e-12);
    // At rest qfrc_bias is the gravity-holding torque; M's arm block is the rigid-body one.
    double tau[2], Ma[2][2];
    plant->true_dynamics().GravityTorque(q, 9.81, tau);
    plant->true_dynamics().MassMatrix(q, Ma);
    mj_fullM(m, M.data(), d->qM);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(d->qfrc_bias[plant->dof_adr(i)], tau[i], 1e-9 * (1 + std::fabs(tau[i])));
      for (int j = 0; j < 2; ++j)
        EXPECT_NEAR(M[plant->dof_adr(i) * m->nv + plant->dof_adr(j)], Ma[i][j], 1e-12);
    }
  }
  ExpectNoMujocoWarnings(d);
  mj_deleteData(d);
}

struct StepResponse {
  double settle_s, undershoot_m, final_err_m, x_dev_m;
};

// Free space, 40 mm above the plate: after the arm has settled, a 10 mm step down in z_c.
StepResponse StepDownInZ(const std::string& gains) {
  const Scenario s =
      ArmScenario("plane", {"/task/initial_gap_m=0.04", "/plant/servo_gains=" + gains});
  auto plant = MakeArm(s);
  plant->Reset();
  Tick k = 0;
  const double x0 = 0.0, z0 = 0.04, z1 = 0.03, T = s.period_s();
  Hold(plant.get(), &k, 125, x0, z0);
  StepResponse r{0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < 250; ++i, ++k) {
    const AdvanceResult a = plant->Advance(k, x0, z1, PathState{x0, 0.0});
    EXPECT_TRUE(a.ok) << a.reason;
    const PlantReading p = plant->Read();
    if (std::fabs(p.z_m - z1) > 0.02 * (z0 - z1)) r.settle_s = (i + 1) * T;
    r.undershoot_m = std::max(r.undershoot_m, z1 - p.z_m);
    r.x_dev_m = std::max(r.x_dev_m, std::fabs(p.x_m - x0));
    r.final_err_m = p.z_m - z1;
  }
  std::printf(
      "%s servo, 10 mm step down in z: within 2 %% for good after %.0f ms, undershoot "
      "%.3f mm, final error %.4f mm, largest x excursion %.4f mm\n",
      gains.c_str(), 1e3 * r.settle_s, 1e3 * r.undershoot_m, 1e3 * r.final_err_m, 1e3 * r.x_dev_m);
  EXPECT_EQ(plant->Read().f_true_N, 0.0);
  ExpectNoMujocoWarnings(plant->data());
  return r;
}

// Stated settling time: within 2 % of a 10 mm z step, for good, in under 40 ms. The step arrives
// as a 4 ms ramp at 2.5 m/s with velocity feed-forward, so it overshoots (bounded at 20 %), as
// the slider's servo does for the same step. The per-joint servos' different speeds move x by
// up to 1 mm on the way, the inertia-matrix gains by up to 0.15 mm. Both end within 0.1 mm
// (Coulomb friction's dead band).
TEST_F(ArmPlantTest, ServoSettlesAfterAStepInZ) {
  const StepResponse pj = StepDownInZ("per_joint");
  EXPECT_LT(pj.settle_s, 0.040);
  EXPECT_LT(pj.undershoot_m, 0.2 * 0.01);
  EXPECT_LT(pj.x_dev_m, 1e-3);
  EXPECT_LT(std::fabs(pj.final_err_m), 0.1e-3);
  const StepResponse im = StepDownInZ("inertia_matrix");
  EXPECT_LT(im.settle_s, 0.040);
  EXPECT_LT(im.undershoot_m, 0.2 * 0.01);
  EXPECT_LT(im.x_dev_m, 0.15e-3);
  EXPECT_LT(std::fabs(im.final_err_m), 0.1e-3);
}

struct Press {
  double f_N, f_sensor_N, plate_z_m, tool_z_m;
};

// Position-commands the roller to depth below the rest surface at x and holds it for 1.5 s.
Press PressAt(const std::string& surface, double x, double depth) {
  const Scenario s = ArmScenario(surface, {"/workpiece/stiffness_amplitude_N_per_m=0",
                                           "/task/path_start_x_m=" + std::to_string(x)});
  auto plant = MakeArm(s);
  plant->Reset();
  Tick k = 0;
  const double z_surface = plant->InitialZ() - s.task.initial_gap_m;
  Hold(plant.get(), &k, 375, x, z_surface - depth);
  const PlantReading r = plant->Read();
  const double plate_z = plant->Extras()[6];  // first workpiece extra: plate_z_m
  ExpectNoMujocoWarnings(plant->data());
  return {r.f_true_N, r.f_sensor_N, plate_z, r.z_m};
}

// The arm pressing statically on the plate (k_e constant, 4000 N/m): force over the plate's
// displacement and over the tool's displacement (which adds the contact's compliance) are k_e
// within 1 %, on the plane, on the slope and on a flank of the sine.
TEST_F(ArmPlantTest, PressingStaticallyMeasuresKeWithinOnePercent) {
  const double k_e = 4000.0;
  for (const auto& [surface, x] :
       {std::pair<std::string, double>{"plane", 0.0}, {"slope", 0.1}, {"sine", 0.0125}}) {
    const Press a = PressAt(surface, x, 0.003), b = PressAt(surface, x, 0.009);
    const double k_plate = -b.f_N / b.plate_z_m;
    const double k_plate2 = -(b.f_N - a.f_N) / (b.plate_z_m - a.plate_z_m);
    const double k_tool = -(b.f_N - a.f_N) / (b.tool_z_m - a.tool_z_m);
    std::printf(
        "%s at x = %.4f m: F = %.3f / %.3f N; k at the plate %.2f N/m (%.3f %%), "
        "two-point %.2f N/m, at the tool %.2f N/m (%.3f %%); sensor - true %.2g N\n",
        surface.c_str(), x, a.f_N, b.f_N, k_plate, 100 * (k_plate / k_e - 1), k_plate2, k_tool,
        100 * (k_tool / k_e - 1), b.f_sensor_N - b.f_N);
    EXPECT_GT(a.f_N, 5.0);
    EXPECT_NEAR(k_plate, k_e, 0.01 * k_e) << surface;
    EXPECT_NEAR(k_plate2, k_e, 0.01 * k_e) << surface;
    EXPECT_NEAR(k_tool, k_e, 0.01 * k_e) << surface;
    EXPECT_NEAR(b.f_sensor_N, b.f_N, 1e-3 * b.f_N) << surface;
  }
}

TEST_F(ArmPlantTest, AnUnreachableCommandEndsTheTickWithAReason) {
  const Scenario s = ArmScenario("plane");
  auto plant = MakeArm(s);
  plant->Reset();
  const AdvanceResult far = plant->Advance(0, 0.9, 0.0, PathState{0.0, 0.0});
  EXPECT_FALSE(far.ok);
  EXPECT_NE(far.reason.find("the command is unreachable: (x, z) = (0.9, 0) m"), std::string::npos)
      << far.reason;
  EXPECT_NE(far.reason.find("reaches at most"), std::string::npos) << far.reason;
  const AdvanceResult nan = plant->Advance(0, 0.0, NAN, PathState{0.0, 0.0});
  EXPECT_FALSE(nan.ok);
  EXPECT_NE(nan.reason.find("not a finite point"), std::string::npos) << nan.reason;
  // The plant still works after a refused command.
  Tick k = 0;
  Hold(plant.get(), &k, 10, 0.0, 0.005);
  ExpectNoMujocoWarnings(plant->data());
}

// A run whose command leaves the workspace ends as diverged, with the reason. At x = 0.1 m the
// tool tilts forwards above the surface and backwards below it; the tilt limit is set just
// above what the checked band needs (no reach margin), and AHI σ = 0.05 overshoots below it.
TEST_F(ArmPlantTest, ARunWhoseCommandLeavesTheWorkspaceEndsAsDiverged) {
  const std::vector<std::string> sets = {"/task/path_start_x_m=0.1", "/task/duration_s=2",
                                         "/task/tracking_start_s=2", "/plant/reach_margin_m=0"};
  const auto arm = MakeArm(ArmScenario("plane", sets));
  const ArmKinematics& k = arm->kinematics();
  // The band checked at x = 0.1 m: z from -f_d / k_min to the initial gap.
  const double lo = -30.0 / 3800.0, hi = 0.01;
  double tilt = 0.0;
  for (int i = 0; i <= 100; ++i)
    tilt = std::max(tilt, std::fabs(k.Tilt(k.Solve(0.1, lo + (hi - lo) * i / 100).q)));
  std::vector<std::string> run_sets = sets;
  run_sets.push_back("/plant/max_tool_tilt_rad=" + std::to_string(tilt + 2e-4));
  const auto s = test::Load("scenarios/arm-sim/plane.json", run_sets, {"*-ahi-0.05"});
  const RunResult r = test::RunAll(s).begin()->second;
  std::printf("tilt limit %.5f rad: outcome %s at tick %lld: %s\n", tilt + 2e-4,
              OutcomeName(r.outcome), static_cast<long long>(r.end_tick), r.reason.c_str());
  EXPECT_EQ(r.outcome, Outcome::kDiverged);
  EXPECT_NE(r.reason.find("the command is unreachable"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("tilted"), std::string::npos) << r.reason;
  EXPECT_EQ(r.metrics["outcome"]["status"], "diverged");
}

TEST_F(ArmPlantTest, AnUnreachablePathIsALoadErrorNamingItsJsonPath) {
  struct Case {
    std::string set, pointer, text;
  };
  for (const Case& c : {Case{"/task/path_start_x_m=0.8", "/task/path_start_x_m",
                             "cannot press at the start of the path"},
                        Case{"/task/path_speed_m_per_s=0.2", "/task/path_speed_m_per_s",
                             "leaves the arm's workspace at x = 0.355 m"},
                        Case{"/workpiece/slope_grade=1", "/workpiece/profile",
                             "the surface under the path takes the roller out"}}) {
    const Scenario s = ArmScenario("slope", {c.set});
    try {
      MakePlant(s);
      ADD_FAILURE() << c.set << " was accepted";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      std::printf("%s -> %s\n", c.set.c_str(), msg.c_str());
      EXPECT_NE(msg.find("slope.json: " + c.pointer + ": "), std::string::npos) << msg;
      EXPECT_NE(msg.find(c.text), std::string::npos) << msg;
    }
  }
}

// The sine plate is a row of capsules of radius ρ along the chords of the curve ρ below the
// profile (along its normal): each capsule's axis ends lie on that inner curve, so the capsules'
// top is the profile within the chord error.
TEST_F(ArmPlantTest, TheSinePlateFollowsTheProfile) {
  const Scenario s = ArmScenario("sine");
  auto plant = MakeArm(s);
  plant->Reset();
  const mjModel* m = plant->model();
  const mjData* d = plant->data();
  const auto& plate = dynamic_cast<const SpringPlate&>(plant->workpiece());
  const SurfaceProfile& profile = plate.profile();
  const std::vector<std::string>& geoms = plate.Fragment().surface_geoms;
  EXPECT_EQ(geoms.size(), 150u);  // 0.3 m of plate in 2 mm chords
  double worst = 0.0;
  for (const std::string& name : geoms) {
    const int g = mj_name2id(m, mjOBJ_GEOM, name.c_str());
    ASSERT_EQ(m->geom_type[g], mjGEOM_CAPSULE) << name;
    const mjtNum* p = d->geom_xpos + 3 * g;
    const mjtNum* R = d->geom_xmat + 9 * g;
    const double rho = m->geom_size[3 * g], half = m->geom_size[3 * g + 1];
    for (double end : {-1.0, 1.0}) {
      // The axis end (the capsule's axis is its z axis), and the profile point ρ above it
      // along the normal there: x = q_x + ρ n_x(x), solved by fixed-point iteration.
      const double qx = p[0] + end * half * R[2], qz = p[2] + end * half * R[8];
      double x = qx, nx = 0.0, nz = 1.0;
      for (int it = 0; it < 50; ++it) {
        const double slope = profile.SlopeAt(x);
        nx = -slope / std::hypot(1.0, slope);
        nz = 1.0 / std::hypot(1.0, slope);
        x = qx + rho * nx;
      }
      worst = std::max(worst, std::fabs(qz + rho * nz - profile.HeightAt(x)));
    }
  }
  EXPECT_LT(worst, 1e-12);
  ExpectNoMujocoWarnings(d);
}

// The workpiece is separable: the steel tape's fragment pastes into models/arm.xml as the
// spring plate's does, and the merged model loads and steps.
TEST_F(ArmPlantTest, TheTapeFragmentPastesIntoTheArmModel) {
  const std::string host = test::ReadFile(ModelsDir() + "/arm.xml");
  const TapeParams tape;
  const MjcfFragment f = BuildTapeFragment(tape, {"roller"});
  mjModel* m = LoadModelFromString(MergeFragment(host, f), "arm.xml");
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "roller"), 0);
  for (const std::string& g : f.surface_geoms) EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, g.c_str()), 0);
  EXPECT_EQ(m->npair, tape.segments);
  mjData* d = mj_makeData(m);
  std::string err;
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(GuardedStep(m, d, &err)) << err;
  ExpectNoMujocoWarnings(d);
  mj_deleteData(d);
  mj_deleteModel(m);
}

// Halving the physics timestep (0.5 ms -> 0.25 ms) changes the headline metrics by less than
// the stated tolerance: overshoot by < 0.5 percentage point, tracking RMSE by < 2 % + 0.001 N.
TEST_F(ArmPlantTest, HalvingTheTimestepKeepsTheHeadlineMetrics) {
  for (const char* surface : {"plane", "sine"}) {
    const std::string file = std::string("scenarios/arm-sim/") + surface + ".json";
    const auto coarse = test::RunAll(test::Load(file));
    const auto fine = test::RunAll(test::Load(file, {"/physics/timestep_s=0.00025"}));
    test::ExpectSameHeadlineMetrics(coarse, fine, 0.5, 0.02, 0.001);
  }
}

TEST_F(ArmPlantTest, SameScenarioSameSeedGivesIdenticalSeries) {
  const auto s = test::Load("scenarios/arm-sim/sine.json", {"/task/duration_s=2"}, {"*-dahi-exp"});
  const RunResult a = test::RunAll(s).begin()->second, b = test::RunAll(s).begin()->second;
  ASSERT_EQ(a.series.rows(), b.series.rows());
  const size_t f = a.series.Index("f_meas_N"), z = a.series.Index("z_m");
  for (size_t i = 0; i < a.series.rows(); ++i) {
    ASSERT_EQ(a.series.At(i, f), b.series.At(i, f)) << i;
    ASSERT_EQ(a.series.At(i, z), b.series.At(i, z)) << i;
  }
}

}  // namespace
}  // namespace fb
