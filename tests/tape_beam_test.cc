// The steel tape workpiece against Euler-Bernoulli beam theory, at the default
// discretisation: static stiffness within 2 % for five load cases and along the roller's path,
// the first bending frequency within 5 %, the self-weight sag, the stage, the roller contact,
// the hinge weights as a quadrature rule and the parameter table.
// Stiffness tests run with gravity off (statics are linear, so the sag would only shift the
// origin); the sag tests run with gravity on. Every simulation must be free of MuJoCo warnings.
//
// The convergence study (error and cost against N and the hinge weights) is the disabled test
// TapeConvergence.DISABLED_Table; scripts/tape_convergence.sh builds and runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/config.h"
#include "plant/mujoco/mujoco_guard.h"
#include "plant/mujoco/mujoco_plant.h"
#include "plant/tape/tape_model.h"
#include "support/mujoco_test.h"
#include "validation/tape_probe.h"

namespace fb {
namespace {

class TapeBeamTest : public test::MujocoTest {};
class TapeModelTest : public test::MujocoTest {};
class TapeConvergence : public test::MujocoTest {};

constexpr double kStiffnessTolerance = 0.02;  // relative, against beam theory
constexpr double kFrequencyTolerance = 0.05;
constexpr double kGravity_m_per_s2 = 9.81;

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += x + "; ";
  return s;
}

// Prints "measured vs theory" and checks the relative error.
void ExpectNear(const char* what, double measured, double theory, const char* unit, double tol) {
  const double err = (measured - theory) / theory;
  std::printf("[tape] %-34s measured %10.4f %s   theory %10.4f %s   error %+6.3f %%\n", what,
              measured, unit, theory, unit, 100.0 * err);
  EXPECT_LT(std::fabs(err), tol) << what << ": measured " << measured << ", theory " << theory;
}

// The paper's tape (TapeParams defaults) at the default segment count.
TapeParams PaperTape() { return TapeParams{}; }

// Deflection of about 1 mm: small against L (geometric nonlinearity ~1e-5), large against
// MuJoCo's round-off.
double ForceFor(double k_theory) { return k_theory * 1e-3; }

void CheckStatic(const char* what, ProbeSupport support, double a_m, double k_theory,
                 const TapeParams& p = PaperTape()) {
  const StaticProbeResult r = ProbeStaticStiffness(p, support, a_m, ForceFor(k_theory));
  EXPECT_TRUE(r.warnings.empty()) << Join(r.warnings);
  EXPECT_TRUE(r.settled) << what << " did not settle in " << r.settle_s << " s";
  ExpectNear(what, r.stiffness_N_per_m, k_theory, "N/m", kStiffnessTolerance);
}

TEST(TapeTheory, PaperTapeNumbers) {
  const TapeParams p = PaperTape();
  const double EI = p.BendingStiffness_N_m2(), L = p.length_m;
  EXPECT_NEAR(EI, 1.0 / 3.0, 1e-12);  // 200e9 · 0.02 · 0.001³ / 12
  EXPECT_NEAR(beam::Cantilever(EI, L, L), 8.0, 1e-9);
  EXPECT_NEAR(beam::ClampedClamped(EI, L, L / 2), 512.0, 1e-9);
  EXPECT_NEAR(beam::SimplySupported(EI, L, L / 2), 128.0, 1e-9);
  // The spring-propped cantilever: its limits and the tip (springs in parallel).
  EXPECT_NEAR(beam::ClampedSpring(EI, L, 0.3, 0.0), beam::Cantilever(EI, L, 0.3), 1e-9);
  EXPECT_NEAR(beam::ClampedSpring(EI, L, L / 2, 1e12), 768.0 * EI / (7.0 * L * L * L), 1e-4);
  EXPECT_NEAR(beam::ClampedSpring(EI, L, L, 300.0), 308.0, 1e-9);
  EXPECT_NEAR(beam::CantileverFrequencyHz(EI, p.MassPerLength_kg_per_m(), L), 3.2615, 1e-4);
  EXPECT_NEAR(p.CantileverOmega1_rad_per_s() / (2 * M_PI),
              beam::CantileverFrequencyHz(EI, p.MassPerLength_kg_per_m(), L), 1e-12);
}

TEST_F(TapeBeamTest, CantileverTipStiffness) {
  const TapeParams p = PaperTape();
  const double EI = p.BendingStiffness_N_m2(), L = p.length_m;
  CheckStatic("cantilever tip 3EI/L^3", ProbeSupport::kCantilever, L, beam::Cantilever(EI, L, L));
}

TEST_F(TapeBeamTest, ClampedClampedMidspanStiffness) {
  const TapeParams p = PaperTape();
  const double EI = p.BendingStiffness_N_m2(), L = p.length_m;
  CheckStatic("clamped-clamped midspan 192EI/L^3", ProbeSupport::kClampedClamped, L / 2,
              beam::ClampedClamped(EI, L, L / 2));
}

TEST_F(TapeBeamTest, SimplySupportedMidspanStiffness) {
  const TapeParams p = PaperTape();
  const double EI = p.BendingStiffness_N_m2(), L = p.length_m;
  CheckStatic("simply supported midspan 48EI/L^3", ProbeSupport::kSimplySupported, L / 2,
              beam::SimplySupported(EI, L, L / 2));
}

TEST_F(TapeBeamTest, ClampedClampedOffCentreStiffness) {
  const TapeParams p = PaperTape();
  const double EI = p.BendingStiffness_N_m2(), L = p.length_m;
  for (double a : {0.2, 0.1}) {
    const std::string what =
        "clamped-clamped a=" + std::to_string(a).substr(0, 3) + " 3EIL^3/a^3b^3";
    CheckStatic(what.c_str(), ProbeSupport::kClampedClamped, a, beam::ClampedClamped(EI, L, a));
  }
}

TEST_F(TapeBeamTest, ClampedPlusEndSpringStiffness) {
  const TapeParams p = PaperTape();  // k_s = support_stiffness_N_per_m (300 N/m)
  const double EI = p.BendingStiffness_N_m2(), L = p.length_m, ks = p.support_stiffness_N_per_m;
  CheckStatic("clamped + end spring, midspan", ProbeSupport::kClampedSpring, L / 2,
              beam::ClampedSpring(EI, L, L / 2, ks));
  CheckStatic("clamped + end spring, tip", ProbeSupport::kClampedSpring, L,
              beam::ClampedSpring(EI, L, L, ks));
  TapeParams soft = p;
  soft.support_stiffness_N_per_m = 20.0;
  CheckStatic("clamped + 20 N/m end spring, a=0.3", ProbeSupport::kClampedSpring, 0.3,
              beam::ClampedSpring(EI, L, 0.3, 20.0), soft);
}

// The relative stiffness errors of loads at n + 1 evenly spaced points of the suite's roller
// path (midspan to 0.15 m beyond), clamped-clamped or clamped + end spring; the probes' MuJoCo
// warnings go to *warnings. A rigid segment cannot bend under the load, so the stiffness varies
// between hinges: the table's cases, all on nodes, do not see it.
std::vector<double> PathErrors(const TapeParams& p, ProbeSupport support, int n,
                               std::vector<std::string>* warnings) {
  const double EI = p.BendingStiffness_N_m2(), L = p.length_m, ks = p.support_stiffness_N_per_m;
  std::vector<double> errors;
  for (int i = 0; i <= n; ++i) {
    const double a = L / 2 + 0.15 * i / n;
    const double k = support == ProbeSupport::kClampedSpring ? beam::ClampedSpring(EI, L, a, ks)
                                                             : beam::ClampedClamped(EI, L, a);
    const StaticProbeResult r = ProbeStaticStiffness(p, support, a, ForceFor(k));
    warnings->insert(warnings->end(), r.warnings.begin(), r.warnings.end());
    errors.push_back(r.stiffness_N_per_m / k - 1.0);
  }
  return errors;
}

double LargestMagnitude(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end(),
                           [](double x, double y) { return std::fabs(x) < std::fabs(y); });
}

TEST_F(TapeBeamTest, StiffnessAlongTheRollerPath) {
  std::vector<std::string> warnings;
  const double worst_cc =
      LargestMagnitude(PathErrors(PaperTape(), ProbeSupport::kClampedClamped, 12, &warnings));
  const double worst_sp =
      LargestMagnitude(PathErrors(PaperTape(), ProbeSupport::kClampedSpring, 12, &warnings));
  EXPECT_TRUE(warnings.empty()) << Join(warnings);
  std::printf(
      "[tape] roller path a = 0.25-0.40 m, worst: clamped %+.3f %%, clamp + spring %+.3f %%\n",
      100.0 * worst_cc, 100.0 * worst_sp);
  EXPECT_LT(std::fabs(worst_cc), kStiffnessTolerance);
  EXPECT_LT(std::fabs(worst_sp), kStiffnessTolerance);
}

// The quadrature behind the hinges (TapeParams::HingeWeight): every rule integrates a constant
// and a line exactly; Gregory's and Simpson's also a cubic, which the trapezoid rule misses by
// ℓ²/12 [f′] (Euler-Maclaurin).
TEST(TapeParams, HingeWeightsAreAQuadratureRule) {
  for (HingeWeights rule :
       {HingeWeights::kUniform, HingeWeights::kGregory, HingeWeights::kSimpson}) {
    TapeParams p;
    p.hinge_weights = rule;
    for (int n : {8, 10, 24, 28, 40, 80}) {
      p.segments = n;
      const double h = 1.0 / n;
      double sum = 0.0, line = 0.0, cubic = 0.0;
      for (int i = 0; i <= n; ++i) {
        const double w = p.HingeWeight(i) * h, x = i * h;
        EXPECT_GT(w, 0.0);
        sum += w;
        line += w * x;
        cubic += w * x * x * x;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12) << n;
      EXPECT_NEAR(line, 0.5, 1e-12) << n;
      const double trapezoid_error = rule == HingeWeights::kUniform ? h * h / 12.0 * 3.0 : 0.0;
      EXPECT_NEAR(cubic - 0.25, trapezoid_error, 1e-12) << n;
    }
  }
  TapeParams p;  // the default: gregory, N = 40
  EXPECT_DOUBLE_EQ(p.HingeWeight(0), 17.0 / 48.0);
  EXPECT_DOUBLE_EQ(p.HingeWeight(37), 49.0 / 48.0);
  EXPECT_DOUBLE_EQ(p.HingeWeight(20), 1.0);
  EXPECT_DOUBLE_EQ(p.HingeStiffness_N_m_per_rad(40),
                   p.BendingStiffness_N_m2() / (17.0 / 48.0 * p.SegmentLength_m()));
  EXPECT_THROW(p.HingeWeight(41), std::out_of_range);
  p.segments = 7;  // the smallest N whose two ends' corrections do not overlap
  double sum = 0.0;
  for (int i = 0; i <= 7; ++i) sum += p.HingeWeight(i);
  EXPECT_NEAR(sum, 7.0, 1e-12);
}

TEST(TapeParams, TheContactTimeConstantSpansThreeSteps) {
  TapeParams p;
  SectionContext cx;
  cx.timestep_s = 0.0004;
  p.contact_timeconst_s = 0.0012;  // 3 × 0.0004 is 0.0012000000000000001 in doubles
  EXPECT_EQ(CheckTape(p, cx), "");
  p.contact_timeconst_s = 0.00119;
  const std::string err = CheckTape(p, cx);
  EXPECT_EQ(err.rfind("contact_timeconst_s: 0.00119 is below 3 * timestep_s = 0.0012 (", 0), 0u)
      << err;
}

TEST(TapeParams, HingeWeightsNeedASegmentCountThatSuitsThem) {
  TapeParams p;
  SectionContext cx;
  cx.timestep_s = 0.0005;
  EXPECT_EQ(CheckTape(p, cx), "");
  p.segments = 6;
  std::string err = CheckTape(p, cx);
  EXPECT_EQ(err.rfind("segments: 6 with hinge_weights = gregory", 0), 0u) << err;
  p.hinge_weights = HingeWeights::kSimpson;
  EXPECT_EQ(CheckTape(p, cx), "");
  p.segments = 27;
  err = CheckTape(p, cx);
  EXPECT_EQ(err.rfind("segments: 27 with hinge_weights = simpson", 0), 0u) << err;
  p.hinge_weights = HingeWeights::kUniform;
  EXPECT_EQ(CheckTape(p, cx), "");
}

TEST_F(TapeBeamTest, CantileverFirstBendingFrequency) {
  // At the default 0.5 ms step and at the paper-exp suite's 1 ms.
  TapeParams p = PaperTape();
  p.damping_ratio = 0.002;  // lightly damped free vibration
  for (double dt : {0.0005, 0.001}) {
    ProbeOptions o;
    o.timestep_s = dt;
    const FrequencyProbeResult r = ProbeCantileverFrequency(p, 6.0, o);
    EXPECT_TRUE(r.warnings.empty()) << Join(r.warnings);
    EXPECT_GE(r.crossings, 15);
    const std::string what =
        "cantilever first bending frequency, dt " + std::to_string(1e3 * dt).substr(0, 3) + " ms";
    ExpectNear(what.c_str(), r.frequency_Hz,
               beam::CantileverFrequencyHz(p.BendingStiffness_N_m2(), p.MassPerLength_kg_per_m(),
                                           p.length_m),
               "Hz", kFrequencyTolerance);
  }
}

TEST_F(TapeBeamTest, SelfWeightSag) {
  // Uniform load q = ρ A g. Clamped-clamped midspan: q L⁴ / (384 EI). Clamped + tip spring,
  // at the tip: (q L⁴ / 8EI) / (1 + k_s L³ / 3EI).
  TapeParams p = PaperTape();
  const double EI = p.BendingStiffness_N_m2(), L = p.length_m;
  const double q = p.MassPerLength_kg_per_m() * kGravity_m_per_s2;
  const TapeRestPose cc = ComputeTapeRestPose(p);
  EXPECT_TRUE(cc.warnings.empty()) << Join(cc.warnings);
  EXPECT_TRUE(cc.settled);
  ExpectNear("self-weight sag, clamped-clamped", 1e3 * cc.sag_m,
             1e3 * q * std::pow(L, 4) / (384.0 * EI), "mm", kStiffnessTolerance);
  p.support = TapeSupport::kElastic;
  const TapeRestPose el = ComputeTapeRestPose(p);
  EXPECT_TRUE(el.warnings.empty()) << Join(el.warnings);
  const double ks = p.support_stiffness_N_per_m;
  ExpectNear("self-weight sag, clamped + spring tip", 1e3 * el.sag_m,
             1e3 * q * std::pow(L, 4) / (8.0 * EI) / (1.0 + ks * L * L * L / (3.0 * EI)), "mm",
             kStiffnessTolerance);
}

// A model assembled the way a host does it: fragment → standalone MJCF → load → bind.
struct Standalone {
  std::unique_ptr<mjModel, MjModelDeleter> m;
  std::unique_ptr<mjData, MjDataDeleter> d;
  std::unique_ptr<TapeBinding> tape;
  explicit Standalone(const TapeParams& p, bool gravity) {
    StandaloneOptions o;
    o.gravity = gravity;
    m.reset(LoadModelFromString(StandaloneTapeMjcf(BuildTapeFragment(p, {}), o), "tape.xml"));
    d.reset(mj_makeData(m.get()));
    tape = std::make_unique<TapeBinding>(m.get(), p, "tape.xml");
    TakeMujocoWarnings();
  }
  void Step(double t) {
    tape->BeforeStep(d.get(), t);
    std::string err;
    ASSERT_TRUE(GuardedStep(m.get(), d.get(), &err)) << err;
    ASSERT_EQ(DivergenceWarningCount(d.get()), 0) << FirstDivergenceWarning(d.get());
  }
};

TEST_F(TapeModelTest, RestPoseHoldsStillUnderGravity) {
  for (TapeSupport support : {TapeSupport::kClamped, TapeSupport::kElastic}) {
    TapeParams p = PaperTape();
    p.support = support;
    const TapeRestPose pose = ComputeTapeRestPose(p);
    Standalone s(p, /*gravity=*/true);
    ApplyTapeRestPose(s.m.get(), s.d.get(), pose, "tape.xml");
    mj_kinematics(s.m.get(), s.d.get());
    const double x = p.clamp_x_m + (support == TapeSupport::kClamped ? 0.5 : 1.0) * p.length_m;
    const double z0 = s.tape->TopSurfaceZ(s.d.get(), x);
    EXPECT_NEAR(p.top_z_m - z0, pose.sag_m, 1e-3 * pose.sag_m);
    const double dt = s.m->opt.timestep;
    for (int k = 0; k < 1000; ++k) s.Step(k * dt);
    mj_kinematics(s.m.get(), s.d.get());
    EXPECT_NEAR(s.tape->TopSurfaceZ(s.d.get(), x), z0, 0.01 * pose.sag_m);
  }
}

TEST_F(TapeModelTest, MovingStageCarriesTheSpringBase) {
  // Gravity off, a slow sine (0.1 Hz) far below every tape mode: quasi-static, the tip follows
  // the stage through the spring in series with the cantilever, w = h k_s / (k_s + 3EI/L³).
  TapeParams p = PaperTape();
  p.support = TapeSupport::kMovingElastic;
  p.stage.profile = StageProfile::kSine;
  p.stage.amplitude_m = 0.005;
  p.stage.frequency_Hz = 0.1;
  Standalone s(p, /*gravity=*/false);
  ASSERT_GE(s.tape->stage_mocap(), 0);
  const int tip = mj_name2id(s.m.get(), mjOBJ_SITE, "tape_tip");
  const double z_rest = p.top_z_m - 0.5 * p.thickness_m;
  const double dt = s.m->opt.timestep;
  const int quarter = static_cast<int>(std::lround(2.5 / dt));
  for (int k = 0; k < quarter; ++k) s.Step(k * dt);
  mj_kinematics(s.m.get(), s.d.get());
  const double ks = p.support_stiffness_N_per_m;
  const double kc = beam::Cantilever(p.BendingStiffness_N_m2(), p.length_m, p.length_m);
  EXPECT_NEAR(s.d->mocap_pos[3 * s.tape->stage_mocap() + 2], s.tape->StageZ(2.5), 1e-6);
  ExpectNear("tip rise, stage at +5 mm", 1e3 * (s.d->site_xpos[3 * tip + 2] - z_rest),
             1e3 * 0.005 * ks / (ks + kc), "mm", 0.01);
}

TEST_F(TapeModelTest, RollerContactIsStiffAndShallow) {
  // 3 N (the paper's f_d) through a 20 mm roller at midspan of the clamped tape, at the
  // default 0.5 ms step and at 1 ms.
  const TapeParams p = PaperTape();
  const double k = beam::ClampedClamped(p.BendingStiffness_N_m2(), p.length_m, p.length_m / 2);
  for (double dt : {0.0005, 0.001}) {
    ProbeOptions o;
    o.timestep_s = dt;
    const RollerProbeResult r = ProbeRollerContact(p, p.length_m / 2, 3.0, 0.02, o);
    EXPECT_TRUE(r.warnings.empty()) << Join(r.warnings);
    EXPECT_TRUE(r.settled);
    EXPECT_GE(r.contacts, 1);
    std::printf("[tape] roller dt=%g ms: %d contacts, penetration %.2e m, force %.4f N\n", 1e3 * dt,
                r.contacts, r.penetration_m, r.contact_force_N);
    EXPECT_LT(r.penetration_m, 0.05 * p.thickness_m);
    EXPECT_NEAR(r.contact_force_N, 3.0, 0.01 * 3.0);
    ExpectNear("roller on clamped tape, midspan", r.stiffness_N_per_m, k, "N/m",
               kStiffnessTolerance);
  }
}

TEST(TapeStage, HeightAtFollowsTheProfile) {
  TapeStageMotion s;
  s.amplitude_m = 0.004;
  s.frequency_Hz = 0.5;
  s.start_s = 1.0;
  s.profile = StageProfile::kSine;
  EXPECT_EQ(s.HeightAt(0.5), 0.0);
  EXPECT_NEAR(s.HeightAt(1.5), 0.004, 1e-15);  // a quarter period after the start
  EXPECT_NEAR(s.HeightAt(2.5), -0.004, 1e-15);
  s.profile = StageProfile::kTriangle;
  EXPECT_EQ(s.HeightAt(1.0), 0.0);
  EXPECT_NEAR(s.HeightAt(1.25), 0.002, 1e-15);
  EXPECT_NEAR(s.HeightAt(1.5), 0.004, 1e-15);
  EXPECT_NEAR(s.HeightAt(2.0), 0.0, 1e-15);
  EXPECT_NEAR(s.HeightAt(2.5), -0.004, 1e-15);
  EXPECT_NEAR(s.HeightAt(3.25), 0.002, 1e-15);
  s.profile = StageProfile::kNone;
  EXPECT_EQ(s.HeightAt(1.5), 0.0);
}

TEST_F(TapeModelTest, FragmentNamesAndLimits) {
  TapeParams p = PaperTape();
  const MjcfFragment f = BuildTapeFragment(p, {"roller"});
  EXPECT_EQ(static_cast<int>(f.surface_geoms.size()), p.segments);
  EXPECT_EQ(static_cast<int>(f.hinge_joints.size()), p.segments);
  EXPECT_TRUE(f.stage_mocap_body.empty());
  EXPECT_NE(f.equality.find("tape_far_clamp"), std::string::npos);
  EXPECT_NE(f.contact.find("geom1=\"roller\" geom2=\"tape_seg0\""), std::string::npos);
  p.support = TapeSupport::kMovingElastic;
  EXPECT_EQ(BuildTapeFragment(p, {}).stage_mocap_body, "tape_stage");
  p.segments = 0;
  EXPECT_THROW(BuildTapeFragment(p, {}), std::invalid_argument);
  p.segments = kMaxTapeSegments + 1;
  EXPECT_THROW(BuildTapeFragment(p, {}), std::invalid_argument);
  // The deepest chain still parses (Debian's tinyxml2 refuses nesting beyond ~96 elements).
  for (TapeSupport support : {TapeSupport::kClamped, TapeSupport::kMovingElastic}) {
    p.segments = kMaxTapeSegments;
    p.support = support;
    Standalone s(p, /*gravity=*/true);
    EXPECT_EQ(s.m->nmocap, support == TapeSupport::kClamped ? 0 : 1);
  }
}

TEST(TapeParams, DeclarationRoundTripsTheStructDefaults) {
  const ParamTable table = TableOf<TapeParams>();
  const TapeParams from = FromValues<TapeParams>(ParamValues::Defaults(table)), d;
  EXPECT_EQ(from.segments, d.segments);
  EXPECT_EQ(from.length_m, d.length_m);
  EXPECT_EQ(from.youngs_modulus_Pa, d.youngs_modulus_Pa);
  EXPECT_EQ(from.damping_ratio, d.damping_ratio);
  EXPECT_EQ(from.support, d.support);
  EXPECT_EQ(from.stage.profile, d.stage.profile);
  EXPECT_EQ(from.stage.amplitude_m, d.stage.amplitude_m);
  EXPECT_EQ(from.contact_impedance, d.contact_impedance);
  EXPECT_EQ(from.hinge_weights, d.hinge_weights);
  EXPECT_EQ(from.hinge_armature_kg_m2, d.hinge_armature_kg_m2);
  EXPECT_EQ(table.size(), 23u);
  const ParamSpec* support = FindParam(table, "support");
  ASSERT_NE(support, nullptr);
  EXPECT_EQ(support->default_choice, "clamped");
  EXPECT_EQ(support->RangeText(), "one of: clamped, elastic, moving_elastic");
}

// The convergence study: run through scripts/tape_convergence.sh (or
// tape_beam_test --gtest_also_run_disabled_tests --gtest_filter=TapeConvergence.*).
TEST_F(TapeConvergence, DISABLED_Table) {
  const TapeParams base = PaperTape();
  const double EI = base.BendingStiffness_N_m2(), L = base.length_m;
  const double ks = base.support_stiffness_N_per_m;
  const double f1 = beam::CantileverFrequencyHz(EI, base.MassPerLength_kg_per_m(), L);
  auto err = [](double measured, double theory) { return 100.0 * (measured - theory) / theory; };
  std::printf(
      "\n| hinge weights | N | tip 3EI/L³ | clamped mid 192EI/L³ | simply supp. mid 48EI/L³ | "
      "clamped a=0.2 m | clamp+spring mid | path, clamped | path, clamp+spring | f₁ "
      "cantilever | roller 3 N mid | wall ms per sim s (clamped) | wall ms per sim s (moving "
      "elastic) |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  struct Row {
    HingeWeights rule;
    int n;
    double armature;
  };
  std::vector<Row> rows;
  // The armature's share of the f₁ error grows with ℓ; the Simpson rows scale it with N.
  for (HingeWeights rule : {HingeWeights::kUniform, HingeWeights::kGregory})
    for (int n : {10, 20, 30, 40, 50, 60, 80}) rows.push_back({rule, n, 1e-4});
  for (int n : {16, 20, 24, 28, 32, 40}) rows.push_back({HingeWeights::kSimpson, n, 1e-4 * n / 40});
  for (const Row& row : rows) {
    TapeParams p = base;
    p.segments = row.n;
    p.hinge_weights = row.rule;
    p.hinge_armature_kg_m2 = row.armature;
    const int n = row.n;
    std::vector<std::string> warnings;
    auto stat = [&](ProbeSupport s, double a, double k) {
      const StaticProbeResult r = ProbeStaticStiffness(p, s, a, ForceFor(k));
      warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
      return err(r.stiffness_N_per_m, k);
    };
    // The error range over loads every 5 mm on the roller's path.
    auto path_range = [&](ProbeSupport s) {
      const std::vector<double> e = PathErrors(p, s, 30, &warnings);
      const auto [lo, hi] = std::minmax_element(e.begin(), e.end());
      char text[64];
      std::snprintf(text, sizeof(text), "%+.2f … %+.2f %%", 100.0 * *lo, 100.0 * *hi);
      return std::string(text);
    };
    const std::string path_cc = path_range(ProbeSupport::kClampedClamped);
    const std::string path_sp = path_range(ProbeSupport::kClampedSpring);
    const double e_tip = stat(ProbeSupport::kCantilever, L, beam::Cantilever(EI, L, L));
    const double e_cc =
        stat(ProbeSupport::kClampedClamped, L / 2, beam::ClampedClamped(EI, L, L / 2));
    const double e_ss =
        stat(ProbeSupport::kSimplySupported, L / 2, beam::SimplySupported(EI, L, L / 2));
    const double e_off = stat(ProbeSupport::kClampedClamped, 0.2, beam::ClampedClamped(EI, L, 0.2));
    const double e_sp =
        stat(ProbeSupport::kClampedSpring, L / 2, beam::ClampedSpring(EI, L, L / 2, ks));
    TapeParams light = p;
    light.damping_ratio = 0.002;
    const FrequencyProbeResult fr = ProbeCantileverFrequency(light, 6.0);
    warnings.insert(warnings.end(), fr.warnings.begin(), fr.warnings.end());
    const RollerProbeResult rr = ProbeRollerContact(p, L / 2, 3.0, 0.02);
    warnings.insert(warnings.end(), rr.warnings.begin(), rr.warnings.end());
    // The fastest of three runs: the machine may be busy with other work.
    auto cost = [](const TapeParams& q) {
      double best = 1e9;
      for (int i = 0; i < 3; ++i) best = std::min(best, ProbeCostPerSimSecond(q, 2.0));
      return best;
    };
    const double cost_cc = cost(p);
    TapeParams moving = p;
    moving.support = TapeSupport::kMovingElastic;
    const double cost_me = cost(moving);
    std::printf(
        "| %s | %d | %+.2f %% | %+.2f %% | %+.2f %% | %+.2f %% | %+.2f %% | %s | %s | %+.2f %% | "
        "%+.2f %% | %.0f | %.0f |\n",
        EnumName(TapeParams::HingeWeightsChoice(), row.rule).c_str(), n, e_tip, e_cc, e_ss, e_off,
        e_sp, path_cc.c_str(), path_sp.c_str(), err(fr.frequency_Hz, f1),
        err(rr.stiffness_N_per_m, beam::ClampedClamped(EI, L, L / 2)), 1e3 * cost_cc,
        1e3 * cost_me);
    EXPECT_TRUE(warnings.empty()) << "N = " << n << ": " << Join(warnings);
  }
  std::printf(
      "\nErrors are (measured − theory)/theory, gravity off; cost is one core, timestep 0.5 ms, "
      "Euler, gravity on, roller pressing 3 N at midspan (fastest of three 2 s runs). Armature "
      "1e-4 kg m², 1e-4 N/40 on the simpson rows.\n");
}

}  // namespace
}  // namespace fb
