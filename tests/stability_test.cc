// The stability verdict: the criterion on synthetic series with known answers, then
// on the slider with AHI at σ below, at and beyond the eq. 42 bound.
#include "metrics/stability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "metrics/metrics_params.h"
#include "support/suite.h"
#include "support/test_support.h"

namespace fb {
namespace {

constexpr double kT = 0.004;  // the suites' control period
constexpr double kFd = 30.0;  // f_d [N]
// The default moving average spans 2·round(0.25 s / T / 2) + 1 = 63 samples; a sine with a
// whole number of periods in it averages to zero, so its residual is the sine itself.
constexpr double kNullHz = 2.0 / (63 * kT);  // 7.94 Hz

struct Synth {
  std::vector<double> t, f, fd;
};

// f(t) = f_d + df(t) over 0..5 s, like a paper-sim run (tracking from 1 s).
Synth Make(const std::function<double(double)>& df) {
  Synth s;
  for (long k = 0; k < 1250; ++k) {
    const double t = k * kT;
    s.t.push_back(t);
    s.fd.push_back(kFd);
    s.f.push_back(kFd + df(t));
  }
  return s;
}

// paper-sim's windows: contact 0-1 s, tracking 1.5-5 s; segments 1.5-2.375 s and 4.125-5 s.
MetricsConfig Cfg() {
  MetricsConfig c;
  c.contact = Window{0.0, 1.0};
  c.tracking = Window{1.5, 5.0};
  c.period_s = kT;
  return c;
}

Stability Judge(const Synth& s) { return ComputeStability(s.t, s.f, s.fd, Cfg()); }

TEST(Stability, DefaultsMatchTheScenarioDeclaration) {
  const StabilityConfig a =
      FromValues<MetricsParams>(ParamValues::Defaults(TableOf<MetricsParams>())).stability;
  const StabilityConfig b;
  EXPECT_EQ(a.detrend_s, b.detrend_s);
  EXPECT_EQ(a.segment_fraction, b.segment_fraction);
  EXPECT_EQ(a.oscillation_pct, b.oscillation_pct);
  EXPECT_EQ(a.min_cycles, b.min_cycles);
  EXPECT_EQ(a.growth_ratio, b.growth_ratio);
  EXPECT_EQ(a.contact_losses, b.contact_losses);
}

// An impact ringing down (ζ = 0.03 at 7.94 Hz, from 30 N below f_d at t = 0.1 s): an
// envelope of 3.7 N at the start of the tracking window, 0.07 N by its end segment.
TEST(Stability, DecayingStepSettles) {
  const double w = 2 * M_PI * kNullHz, decay = 0.03 * w;
  const Synth s = Make([&](double t) {
    return t < 0.1 ? -kFd : -kFd * std::exp(-decay * (t - 0.1)) * std::cos(w * (t - 0.1));
  });
  const Stability st = Judge(s);
  EXPECT_EQ(st.verdict, Verdict::kSettled) << st.reason;
  // The first peak inside the segment comes within half a period of its start.
  const double at_start = kFd * std::exp(-decay * 1.4);  // 3.70 N
  EXPECT_LE(st.envelope_start_N, at_start);
  EXPECT_GE(st.envelope_start_N, at_start * std::exp(-decay * 0.5 / kNullHz));
  EXPECT_LE(st.envelope_end_N, kFd * std::exp(-decay * 4.025));  // 0.071 N
  // √2·rms of the decaying sine over the start segment: 3.70·sqrt((1 − e^{−2aL})/(2aL)).
  const double L = 0.875;
  EXPECT_NEAR(st.amplitude_start_N,
              at_start * std::sqrt((1 - std::exp(-2 * decay * L)) / (2 * decay * L)), 0.05);
  EXPECT_LT(st.amplitude_end_N, 0.06);
  EXPECT_LT(st.growth, 0.03);
  EXPECT_DOUBLE_EQ(st.amplitude_min_N, 0.3);  // 1 % of 30 N
  EXPECT_EQ(st.sign_changes, 0);
  EXPECT_EQ(st.contact_losses, 0);
  EXPECT_TRUE(st.within_band_at_end);
  EXPECT_DOUBLE_EQ(st.start.t0_s, 1.5);
  EXPECT_DOUBLE_EQ(st.start.t1_s, 2.375);
  EXPECT_DOUBLE_EQ(st.end.t0_s, 4.125);
  EXPECT_DOUBLE_EQ(st.end.t1_s, 5.0);
}

// A limit cycle of 1.2 N (4 % of f_d) about a 0.2 N offset, inside the 5 % band.
TEST(Stability, SustainedOscillationOscillates) {
  const Synth s = Make([](double t) { return 0.2 + 1.2 * std::sin(2 * M_PI * kNullHz * t); });
  const Stability st = Judge(s);
  EXPECT_EQ(st.verdict, Verdict::kOscillating) << st.reason;
  EXPECT_NEAR(st.amplitude_start_N, 1.2, 0.01);
  EXPECT_NEAR(st.amplitude_end_N, 1.2, 0.01);
  EXPECT_NEAR(st.growth, 1.0, 0.01);
  EXPECT_NEAR(st.envelope_end_N, 1.4, 0.01);
  // The end segment's evaluable part (4.125 s to 5 s less half the average) holds about
  // 0.752 s × 7.94 Hz = 6 cycles, 12 sign changes.
  EXPECT_GE(st.sign_changes, 11);
  EXPECT_LE(st.sign_changes, 12);
  EXPECT_NEAR(st.frequency_Hz, kNullHz, 0.6);
  EXPECT_TRUE(st.within_band_at_end);
  EXPECT_EQ(st.contact_losses, 0);
}

// Below A_min the same oscillation is not one: 0.25 N < 0.3 N.
TEST(Stability, SmallOscillationSettles) {
  const Synth s = Make([](double t) { return 0.25 * std::sin(2 * M_PI * kNullHz * t); });
  const Stability st = Judge(s);
  EXPECT_EQ(st.verdict, Verdict::kSettled) << st.reason;
  EXPECT_NEAR(st.amplitude_end_N, 0.25, 0.005);
}

// An oscillation whose amplitude grows as 0.3 e^{λ(t − 1.5)}, λ = 0.6/s: between the
// segments' centres (1.94 s and 4.5 s of evaluable samples) it grows by e^{0.6·2.56} ≈ 4.6.
TEST(Stability, GrowingEnvelopeIsUnstable) {
  const double lambda = 0.6;
  const Synth s = Make([&](double t) {
    return 0.3 * std::exp(lambda * (t - 1.5)) * std::sin(2 * M_PI * kNullHz * t);
  });
  const Stability st = Judge(s);
  EXPECT_EQ(st.verdict, Verdict::kUnstable) << st.reason;
  EXPECT_NEAR(st.growth, std::exp(lambda * (4.5 - 1.94)), 0.3);
  EXPECT_GT(st.amplitude_end_N, 1.3);
  EXPECT_GT(st.envelope_end_N, st.envelope_start_N * 4.0);
  EXPECT_FALSE(st.within_band_at_end);  // it ends above 4 N
  EXPECT_EQ(st.contact_losses, 0);
}

// A tracked disturbance: the error follows a 0.5 Hz surface with 2 N, beyond the 1.5 N band
// (HI on the sine surface does this). The average removes all but 1 − sinc(π·0.5·0.252) =
// 2.6 % of it, 0.05 N, from the residual.
TEST(Stability, TrackedSineDisturbanceSettles) {
  const Synth s = Make([](double t) { return 2.0 * std::sin(M_PI * t); });
  const Stability st = Judge(s);
  EXPECT_EQ(st.verdict, Verdict::kSettled) << st.reason;
  EXPECT_NEAR(st.envelope_start_N, 2.0, 0.01);
  EXPECT_NEAR(st.envelope_end_N, 2.0, 0.01);
  EXPECT_NEAR(st.amplitude_end_N, 2.0 * 0.026, 0.015);
  EXPECT_EQ(st.sign_changes, 0);
  EXPECT_FALSE(st.within_band_at_end);
  EXPECT_EQ(st.contact_losses, 0);
}

// The force drops to zero for 20 ms every 0.5 s from 1.6 s: 7 losses while tracking (1.6,
// 2.1, …, 4.6 s) and one at 1.1 s, before the tracking window, which does not count.
TEST(Stability, RepeatedContactLossIsUnstable) {
  const Synth s = Make([](double t) {
    const double phase = std::fmod(t - 0.1, 0.5);
    return t > 1.0 && phase < 0.02 ? -kFd : 0.0;
  });
  const Stability st = Judge(s);
  EXPECT_EQ(st.verdict, Verdict::kUnstable) << st.reason;
  EXPECT_EQ(st.contact_losses, 7);
  EXPECT_NE(st.reason.find("contact lost 7 times"), std::string::npos) << st.reason;
}

// One loss is not "repeated": the default needs two.
TEST(Stability, OneContactLossIsNotEnough) {
  const Synth s = Make([](double t) { return t >= 3.0 && t < 3.02 ? -kFd : 0.0; });
  const Stability st = Judge(s);
  EXPECT_EQ(st.contact_losses, 1);
  EXPECT_EQ(st.verdict, Verdict::kSettled) << st.reason;
}

// Bounced off once and never back: the error is a constant -f_d, nothing oscillates, and yet
// the run has not settled.
TEST(Stability, ContactLostForGoodIsUnstable) {
  const Synth s = Make([](double t) { return t >= 3.0 ? -kFd : 0.0; });
  const Stability st = Judge(s);
  EXPECT_EQ(st.contact_losses, 1);
  EXPECT_EQ(st.verdict, Verdict::kUnstable) << st.reason;
  EXPECT_NE(st.reason.find("not regained by t = 4.996 s"), std::string::npos) << st.reason;
}

TEST(Stability, NonFiniteForceIsUnstable) {
  const Synth s = Make([](double t) { return t > 4.0 ? std::nan("") : 0.0; });
  EXPECT_EQ(Judge(s).verdict, Verdict::kUnstable);
}

// A run that ended at 2 s (diverged) leaves nothing of the end segment to judge.
TEST(Stability, TooShortIsUndetermined) {
  Synth s = Make([](double) { return 0.0; });
  s.t.resize(500);
  s.f.resize(500);
  s.fd.resize(500);
  const Stability st = Judge(s);
  EXPECT_EQ(st.verdict, Verdict::kUndetermined) << st.reason;
  EXPECT_STREQ(VerdictName(st.verdict), "undetermined");
}

// The shortest run that gives a verdict is the verdict's own boundary: a steady series one
// tick shorter is undetermined and names that length, one of that length settles. Tracking
// from 1.5 s (paper-sim), from 0.2 s (before h samples: the start segment loses some), with
// another averaging window, fraction and period.
TEST(Stability, ShortestJudgedTicksIsTheVerdictsBoundary) {
  struct Case {
    double from_s, period_s;
    StabilityConfig sc;
  };
  StabilityConfig wide;
  wide.detrend_s = 0.5;
  wide.segment_fraction = 0.1;
  const std::vector<Case> cases = {
      {1.5, kT, {}}, {0.2, kT, {}}, {1.0, 0.002, wide}, {0.0, 0.01, {}}};
  for (const Case& c : cases) {
    const Tick n = ShortestJudgedTicks(c.from_s, c.period_s, c.sc);
    ASSERT_GT(n, 0) << c.from_s;
    const auto judge = [&](Tick ticks) {
      Synth s;
      for (Tick k = 0; k < ticks; ++k) {
        s.t.push_back(TickTime(k, c.period_s));
        s.fd.push_back(kFd);
        s.f.push_back(kFd);
      }
      MetricsConfig cfg;
      cfg.contact = Window{0.0, c.from_s};
      cfg.tracking = Window{c.from_s, TickTime(ticks, c.period_s)};
      cfg.period_s = c.period_s;
      return ComputeStability(s.t, s.f, s.fd, cfg, c.sc);
    };
    const Stability at = judge(n), before = judge(n - 1);
    EXPECT_EQ(at.verdict, Verdict::kSettled) << c.from_s << ": " << at.reason;
    EXPECT_EQ(before.verdict, Verdict::kUndetermined) << c.from_s << ": " << before.reason;
    char need[64];
    std::snprintf(need, sizeof(need), "a verdict needs duration_s >= %g s",
                  TickTime(n, c.period_s));
    EXPECT_NE(before.reason.find(need), std::string::npos) << before.reason;
  }
  // paper-sim's window by hand: each quarter of L = D - 1.5 s holds L/4/T samples, the last
  // h = 31 of the end quarter without their whole window, and needs 2h + 1 = 63, so
  // L/4 >= 94 T: D >= 1.5 + 1.504 = 3.004 s, 751 ticks.
  EXPECT_EQ(ShortestJudgedTicks(1.5, kT), 751);
}

// A run that ended early (diverged) is not told to run longer.
TEST(Stability, AnEarlyEndIsNamedAsSuch) {
  Synth s = Make([](double) { return 0.0; });
  s.t.resize(500);
  s.f.resize(500);
  s.fd.resize(500);
  const Stability st = Judge(s);
  EXPECT_NE(st.reason.find("the run ended at t = 1.996 s, before its tracking window did"),
            std::string::npos)
      << st.reason;
}

// The slider on the plane with AHI (paper-sim's ahi-0.05 variant, σ overridden): the eq. 42
// bound is 0.444 for m_d = 1, b_d = 200, T = 4 ms.
class SliderSigma : public ::testing::Test {
 protected:
  static RunResult RunAt(double sigma) {
    char set[64];
    std::snprintf(set, sizeof(set), "/control/controller/sigma=%g", sigma);
    auto r =
        test::RunAll(test::Load("scenarios/paper-sim/plane.json",
                                {set, "/control/controller/allow_unstable=true"}, {"*ahi-0.05"}));
    return r.begin()->second;
  }
  static std::string Verdict(const RunResult& r) { return r.metrics["stability"]["verdict"]; }
};

TEST_F(SliderSigma, BelowTheFrictionLimitCycleItSettles) {
  const RunResult r = RunAt(0.1);
  EXPECT_EQ(r.outcome, Outcome::kCompleted);
  EXPECT_EQ(Verdict(r), "settled") << r.metrics["stability"].dump();
  EXPECT_LT(test::Metric(r, "/stability/oscillation_amplitude_end_N"), 0.1);
}

// Within the bound, Coulomb friction (3 N) and the integral term make a limit cycle on the
// plane: about 1.1 N at 6.7 Hz, not growing.
TEST_F(SliderSigma, Sigma04Oscillates) {
  const RunResult r = RunAt(0.4);
  EXPECT_EQ(r.outcome, Outcome::kCompleted);
  EXPECT_EQ(Verdict(r), "oscillating") << r.metrics["stability"].dump();
  EXPECT_NEAR(test::Metric(r, "/stability/oscillation_amplitude_end_N"), 1.08, 0.2);
  EXPECT_NEAR(test::Metric(r, "/stability/frequency_Hz"), 6.7, 1.0);
  EXPECT_LT(test::Metric(r, "/stability/oscillation_growth"), 2.0);
  EXPECT_EQ(test::Metric(r, "/stability/contact_losses_tracking"), 0);
  EXPECT_EQ(test::Metric(r, "/controller/sigma"), 0.4);
  EXPECT_EQ(r.metrics["controller"]["allow_unstable"], true);
  EXPECT_NEAR(test::Metric(r, "/controller/sigma_bound"), 0.8 / 1.8, 1e-12);
}

TEST_F(SliderSigma, Sigma06BeyondTheBoundOscillatesHarder) {
  const RunResult r = RunAt(0.6);
  EXPECT_EQ(Verdict(r), "oscillating") << r.metrics["stability"].dump();
  EXPECT_GT(test::Metric(r, "/stability/oscillation_amplitude_end_N"), 1.5);
  EXPECT_FALSE(r.metrics["stability"]["within_band_at_end"].get<bool>());
}

TEST_F(SliderSigma, Sigma099LosesContactAndIsUnstable) {
  const RunResult r = RunAt(0.99);
  EXPECT_EQ(r.outcome, Outcome::kCompleted);
  EXPECT_EQ(Verdict(r), "unstable") << r.metrics["stability"].dump();
  EXPECT_GE(test::Metric(r, "/stability/contact_losses_tracking"), 10);
}

// The CLI: a completed but unstable run exits 0 and says so on stderr, even with -q, and the
// table shows the verdict.
TEST(StabilityCli, UnstableRunIsFlaggedOnStderrAndInTheTable) {
  const std::string out = test::TempDir("stability_cli");
  const auto r = test::RunCli(
      "run scenarios/paper-sim/plane.json --only '*ahi-0.05' -q --out " + out +
      " --set /control/controller/sigma=0.99 --set /control/controller/allow_unstable=true");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("forcebench: run sim-slider-plane-ahi-0.05 is unstable: contact lost"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("stability"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("completed  unstable"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace fb
