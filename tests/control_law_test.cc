// Control laws against the analytic spring plant (paper eq. 9, 22, 29, 42).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "control/ahi.h"
#include "control/dahi.h"
#include "control/hi.h"
#include "control/pi.h"
#include "control/registry.h"
#include "support/analytic_plant.h"

namespace fb {
namespace {

constexpr double kT = 0.004;

ParamValues Values(const std::string& type) {
  return ParamValues::Defaults(FindController(type)->section.table);
}

std::unique_ptr<Controller> Make(const std::string& type, const ParamValues& v) {
  const ControllerEntry* e = FindController(type);
  return e->make(e->section.bind(v), kT);
}

const SectionContext kCx{kT, kT / 8};

// HI on a surface moving along its normal at v: the steady error is b_d·v (eq. 22).
TEST(ControlLaw, HiRampErrorIsBdTimesSpeed) {
  for (const char* disc : {"explicit", "zoh"}) {
    ParamValues v = Values("hi");
    v.SetChoice("discretization", disc);
    auto hi = Make("hi", v);
    const double speed = 0.002;  // [m/s], towards the tool
    test::SpringWorld w{4000.0, [&](double t) { return speed * t; }};
    const double err = test::RunAnalytic(*hi, w, 30.0, 0.0, kT, 5000);
    const double expected = 200.0 * speed;
    std::printf("HI (%s) ramp %.3f m/s: steady error %.5f N, b_d*v = %.5f N\n", disc, speed, err,
                expected);
    EXPECT_NEAR(err, expected, 0.02 * expected);
  }
}

// AHI removes the ramp error: the integral term ρ carries b_d·v.
TEST(ControlLaw, AhiRampErrorGoesToZero) {
  ParamValues v = Values("ahi");
  v.SetNum("sigma", 0.05);
  auto ahi = Make("ahi", v);
  const double speed = 0.002;
  test::SpringWorld w{4000.0, [&](double t) { return speed * t; }};
  const double err = test::RunAnalytic(*ahi, w, 30.0, 0.0, kT, 5000);
  std::printf("AHI sigma=0.05 ramp: steady error %.3e N (HI would give %.3f N)\n", err,
              200.0 * speed);
  EXPECT_LT(std::fabs(err), 0.01 * 200.0 * speed);
}

// With k_d != 0 on a static surface: Δf = k_d/(k_d+k_e)·[k_e(z_e − z_d) − f_d] (eq. 9).
TEST(ControlLaw, StiffnessTermSteadyErrorMatchesEq9) {
  const double k_e = 4000.0, k_d = 1000.0, z_e = 0.01, z_d = 0.0, f_d = 30.0;
  ParamValues v = Values("hi");
  v.SetNum("k_d_N_per_m", k_d);
  auto hi = Make("hi", v);
  test::SpringWorld w{k_e, [&](double) { return z_e; }};
  const double err = test::RunAnalytic(*hi, w, f_d, z_d, kT, 5000);
  const double expected = k_d / (k_d + k_e) * (k_e * (z_e - z_d) - f_d);
  std::printf("HI k_d=%.0f: steady error %.5f N, eq. 9 gives %.5f N\n", k_d, err, expected);
  EXPECT_NEAR(err, expected, 0.01 * std::fabs(expected));
}

TEST(ControlLaw, HiReachesDesiredForceOnStaticSurface) {
  auto hi = Make("hi", Values("hi"));
  test::SpringWorld w{4000.0, [](double) { return -0.005; }};  // 5 mm below the start
  double f = 0.0;
  const double err = test::RunAnalytic(*hi, w, 30.0, 0.0, kT, 2000, &f);
  EXPECT_NEAR(f, 30.0, 1e-6);
  EXPECT_NEAR(err, 0.0, 1e-6);
}

// Too little force drives e down, so the tool presses harder (the sign convention).
TEST(ControlLaw, TooLittleForceMovesTheToolDown) {
  auto hi = Make("hi", Values("hi"));
  ControlInput in;
  in.f_e_N = 0.0;
  in.f_d_N = 30.0;
  in.z_d_m = 0.1;
  const ControlOutput out = hi->Update(in);
  EXPECT_LT(out.z_c_m, 0.1);
  EXPECT_EQ(out.x_c_m, 0.0);
}

TEST(ControlLaw, DahiSigmaStaysInRangeAndFallsWithError) {
  for (bool exp_mode : {false, true}) {
    DahiParams p;
    p.mode = exp_mode ? DahiMode::kExp : DahiMode::kRecip;
    p.alpha_per_N = exp_mode ? 0.2 : 20.0;
    p.beta_s_per_N = 0.03;
    p.U = exp_mode ? 2.25 : 20.0;
    p.sigma_max = 0.05;
    double prev = 1.0;
    for (double df = 0.0; df <= 1000.0; df = df * 1.5 + 0.01) {
      for (double sign : {-1.0, 1.0}) {
        const double s = DahiSigma(p, sign * df, 0.0);
        EXPECT_GE(s, 0.0);
        EXPECT_LE(s, p.sigma_max);
        EXPECT_LE(s, prev + 1e-15) << "σ must not grow with |Δf| (" << df << ")";
      }
      prev = DahiSigma(p, df, 0.0);
    }
    EXPECT_LT(DahiSigma(p, 30.0, 0.0), 0.2 * DahiSigma(p, 0.1, 0.0));
    EXPECT_LT(DahiSigma(p, 0.1, 600.0), DahiSigma(p, 0.1, 0.0));  // |Δf'| lowers σ too
    // Every input, even inf and NaN, gives a finite σ in range.
    for (double bad : {double(INFINITY), -double(INFINITY), double(NAN), 1e308}) {
      const double s = DahiSigma(p, bad, bad);
      EXPECT_TRUE(std::isfinite(s));
      EXPECT_GE(s, 0.0);
      EXPECT_LE(s, p.sigma_max);
    }
  }
}

TEST(ControlLaw, DahiSigmaMatchesEq29) {
  DahiParams p;
  p.mode = DahiMode::kRecip;
  p.alpha_per_N = 2.0;
  p.beta_s_per_N = 0.5;
  p.U = 3.0;
  p.sigma_max = 1.0;
  EXPECT_DOUBLE_EQ(DahiSigma(p, -1.5, 4.0), 1.0 / (2.0 * 1.5 + 0.5 * 4.0 + 3.0));
  p.mode = DahiMode::kExp;
  EXPECT_DOUBLE_EQ(DahiSigma(p, 0.5, -0.2), 1.0 / (std::exp(1.0) + std::exp(0.1) + 3.0));
  p.sigma_max = 0.1;
  EXPECT_DOUBLE_EQ(DahiSigma(p, 0.0, 0.0), 0.1);  // capped
}

TEST(ControlLaw, StabilityBoundOfEq42) {
  EXPECT_NEAR(SigmaStabilityBound(1.0, 200.0, kT), 0.8 / 1.8, 1e-15);
  AhiParams v;
  v.sigma = 0.9;
  const std::string err = CheckAhi(v, kCx);
  EXPECT_NE(err.find("sigma: 0.9 breaks the stability bound 0 < σ < 0.444"), std::string::npos)
      << err;
  EXPECT_NE(err.find("b_d=200"), std::string::npos) << err;
  v.allow_unstable = true;
  EXPECT_EQ(CheckAhi(v, kCx), "");
  v.allow_unstable = false;
  v.sigma = 0.4;
  EXPECT_EQ(CheckAhi(v, kCx), "");
}

TEST(ControlLaw, ExplicitEulerLimitIsRejected) {
  HiParams v;
  v.b_d_N_s_per_m = 500.0;  // b_d T / m_d = 2.0
  EXPECT_NE(CheckImpedance(v, kT).find("explicit-Euler limit"), std::string::npos);
  v.discretization = "zoh";
  EXPECT_EQ(CheckImpedance(v, kT), "");
}

// The paper's experiment values (b_d T / m_d = 1.8) are stable in the explicit form.
TEST(ControlLaw, PaperExperimentValuesConverge) {
  ParamValues v = Values("hi");
  v.SetNum("b_d_N_s_per_m", 450.0);
  auto hi = Make("hi", v);
  test::SpringWorld w{500.0, [](double) { return -0.002; }};
  double f = 0.0;
  test::RunAnalytic(*hi, w, 3.0, 0.0, kT, 20000, &f);
  EXPECT_NEAR(f, 3.0, 1e-6);
}

// PI on a static spring behind an ideal one-period servo: once in contact the force error
// falls by the factor 1 − λ per tick, λ = k K_i T (the tuning rule of control/pi.h).
TEST(ControlLaw, PiContactResponseIsFirstOrderWithRateLambda) {
  const double k = 4000.0;
  PiParams p;  // the defaults: K_p = 0, K_i = 0.00625 m/(N s), λ = 0.1 at 4000 N/m
  PiController pi(p, kT);
  test::SpringWorld w{k, [](double) { return -0.005; }};  // 5 mm below the start
  pi.Reset();
  double z_c = 0.0, prev_err = 0.0;
  int checked = 0;
  for (long k_tick = 0; k_tick < 400; ++k_tick) {
    ControlInput in;
    in.t_s = k_tick * kT;
    in.f_e_N = w.Force(z_c, in.t_s);
    in.f_d_N = 30.0;
    const double err = in.f_e_N - in.f_d_N;
    // In contact for two ticks in a row, not yet at rounding level: the ratio is exact.
    if (in.f_e_N > 0.0 && prev_err > -30.0 && std::fabs(prev_err) > 1e-3) {
      EXPECT_NEAR(err / prev_err, 1.0 - k * p.ki_m_per_N_s * kT, 1e-9) << "tick " << k_tick;
      ++checked;
    }
    prev_err = err;
    z_c = pi.Update(in).z_c_m;
  }
  std::printf("PI: %d ticks with Δf_k+1/Δf_k = 1 - λ = %.3f; final error %.2e N\n", checked,
              1.0 - k * p.ki_m_per_N_s * kT, prev_err);
  EXPECT_GT(checked, 80);  // 30 N · 0.9^80 ≈ 0.007 N: every tick down to the 1e-3 N floor
  EXPECT_NEAR(prev_err, 0.0, 1e-6);
}

// The loop is type 1 in position: a surface moving at v leaves Δf = v / K_i (HI: b_d v).
TEST(ControlLaw, PiRampErrorIsSpeedOverKi) {
  for (double kp : {0.0, 2e-5}) {
    PiParams p;
    p.kp_m_per_N = kp;
    PiController pi(p, kT);
    const double speed = 0.002;
    test::SpringWorld w{4000.0, [&](double t) { return speed * t; }};
    const double err = test::RunAnalytic(pi, w, 30.0, 0.0, kT, 5000);
    const double expected = speed / p.ki_m_per_N_s;
    std::printf("PI K_p=%g ramp %.3f m/s: steady error %.5f N, v/K_i = %.5f N\n", kp, speed, err,
                expected);
    EXPECT_NEAR(err, expected, 0.01 * expected);
  }
}

// Peak force after a long approach at the speed limit, with and without anti-windup.
double PiPeakAfterApproach(double antiwindup_time_s, double* sent_max = nullptr) {
  PiParams p;
  p.max_speed_m_per_s = 0.01;  // 2 s for the 20 mm gap; K_i f_d alone would ask 0.19 m/s
  p.antiwindup_time_s = antiwindup_time_s;
  PiController pi(p, kT);
  test::SpringWorld w{4000.0, [](double) { return -0.02; }};
  pi.Reset();
  double z_c = 0.0, peak = 0.0, e_step = 0.0;
  for (long k = 0; k < 2000; ++k) {
    ControlInput in;
    in.t_s = k * kT;
    in.f_e_N = w.Force(z_c, in.t_s);
    in.f_d_N = 30.0;
    peak = std::max(peak, in.f_e_N);
    const double z = pi.Update(in).z_c_m;
    e_step = std::max(e_step, std::fabs(z - z_c));
    z_c = z;
  }
  if (sent_max) *sent_max = e_step;
  return peak;
}

TEST(ControlLaw, PiAntiWindupKeepsTheApproachFromOvershooting) {
  double step = 0.0;
  const double with = PiPeakAfterApproach(kT, &step);
  const double without = PiPeakAfterApproach(1e9);  // the bleed term vanishes: plain windup
  std::printf(
      "PI after a 2 s approach at 10 mm/s: peak %.3f N with back-calculation, %.3f N "
      "without (f_d = 30 N)\n",
      with, without);
  EXPECT_LT(with, 30.0 * 1.001);
  EXPECT_GT(without, 30.0 * 2.0);
  EXPECT_LE(step, 0.01 * kT * (1 + 1e-12)) << "the speed limit holds every tick";
}

TEST(ControlLaw, PiStrokeLimitHoldsAndItsChecksName) {
  PiParams p;
  p.max_offset_m = 0.01;
  PiController pi(p, kT);
  ControlInput in;
  in.f_d_N = 30.0;  // never any force: the law asks ever further down
  ControlOutput out;
  for (long k = 0; k < 1000; ++k) {
    in.t_s = k * kT;
    out = pi.Update(in);
  }
  EXPECT_DOUBLE_EQ(out.z_c_m, -0.01);
  EXPECT_EQ(pi.TelemetryNames()[3], "limit_active");
  EXPECT_EQ(pi.Telemetry()[3], 1.0);
  // With T_t = T the integrator sits where the command is: it asks one step beyond it only.
  EXPECT_NEAR(pi.Telemetry()[2], -0.01 - p.ki_m_per_N_s * kT * 30.0, 1e-12);
  p.antiwindup_time_s = 0.5 * kT;
  EXPECT_NE(CheckPi(p, kCx).find("antiwindup_time_s: 0.002 is below the control period"),
            std::string::npos);
  p = PiParams{};
  p.ki_m_per_N_s = 0.0;
  EXPECT_NE(CheckPi(p, kCx).find("K_p and K_i are both 0"), std::string::npos);
}

}  // namespace
}  // namespace fb
