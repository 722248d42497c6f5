// Metric functions on synthetic series with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "metrics/force_metrics.h"

namespace fb {
namespace {

constexpr double kT = 0.001;

struct Synth {
  std::vector<double> t, f, fd;
};

// f(t): 0 until t0, then a second-order step response with overshoot to f_d = 10.
Synth StepResponse(double zeta, double wn, double t0, double t_end) {
  Synth s;
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  for (long k = 0; k * kT < t_end; ++k) {
    const double t = k * kT;
    s.t.push_back(t);
    s.fd.push_back(10.0);
    if (t < t0) {
      s.f.push_back(0.0);
    } else {
      const double u = t - t0;
      s.f.push_back(10.0 * (1 - std::exp(-zeta * wn * u) *
                                    (std::cos(wd * u) +
                                     zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * u))));
    }
  }
  return s;
}

MetricsConfig Cfg(double t_contact_end, double t_end) {
  MetricsConfig c;
  c.contact_threshold_N = 0.5;
  c.settling_band_pct = 5.0;
  c.contact = Window{0.0, t_contact_end};
  c.tracking = Window{t_contact_end, t_end};
  c.period_s = kT;
  return c;
}

TEST(Metrics, OvershootOfASecondOrderStepMatchesTheFormula) {
  const double zeta = 0.3, wn = 50.0;
  const Synth s = StepResponse(zeta, wn, 0.1, 2.0);
  const ForceMetrics m = ComputeForceMetrics(s.t, s.f, s.fd, Cfg(1.0, 2.0));
  const double expected = 100.0 * std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(m.contact.overshoot_pct, expected, 0.05);
  EXPECT_NEAR(m.contact.peak_force_N, 10.0 * (1 + expected / 100), 0.005);
  // Settling into ±5 %: the envelope exp(−ζ ωn t)/sqrt(1−ζ²) bounds it from above.
  const double envelope_ts = -std::log(0.05 * std::sqrt(1 - zeta * zeta)) / (zeta * wn);
  EXPECT_GT(m.contact.settling_time_s, 0.0);
  EXPECT_LE(m.contact.settling_time_s, envelope_ts + kT);
  // t_contact: the first sample above 0.5 N after t0 = 0.1.
  EXPECT_GT(m.contact.t_contact_s, 0.1);
  EXPECT_LT(m.contact.t_contact_s, 0.11);
  EXPECT_GT(m.contact.rise_time_s, 0.0);
}

TEST(Metrics, NoOvershootIsZeroNotNegative) {
  const Synth s = StepResponse(0.9, 50.0, 0.0, 2.0);
  const ForceMetrics m = ComputeForceMetrics(s.t, s.f, s.fd, Cfg(1.0, 2.0));
  EXPECT_GE(m.contact.overshoot_pct, 0.0);
  EXPECT_LT(m.contact.overshoot_pct, 0.2);
}

TEST(Metrics, TrackingErrorsOfAKnownSine) {
  Synth s;
  const double a = 0.5;
  for (long k = 0; k < 10000; ++k) {
    s.t.push_back(k * kT);
    s.fd.push_back(3.0);
    s.f.push_back(3.0 + 0.1 + a * std::sin(2 * M_PI * 5.0 * k * kT));  // whole periods
  }
  const ForceMetrics m = ComputeForceMetrics(s.t, s.f, s.fd, Cfg(2.0, 10.0));
  EXPECT_NEAR(m.tracking.mean_err_N, 0.1, 1e-9);
  EXPECT_NEAR(m.tracking.rmse_N, std::sqrt(0.1 * 0.1 + a * a / 2), 1e-6);
  EXPECT_NEAR(m.tracking.max_abs_err_N, 0.6, 1e-6);
  EXPECT_EQ(m.tracking.samples, 8000u);
  EXPECT_NEAR(m.tracking.iae_N_s, m.tracking.mae_N * 8000 * kT, 1e-9);
}

TEST(Metrics, ContactLossesCountDropsAfterFirstContact) {
  Synth s;
  const std::vector<double> f = {0, 0, 2, 2, 0, 0, 2, 0, 2, 2};
  for (size_t k = 0; k < f.size(); ++k) {
    s.t.push_back(k * kT);
    s.f.push_back(f[k]);
    s.fd.push_back(2.0);
  }
  const ForceMetrics m = ComputeForceMetrics(s.t, s.f, s.fd, Cfg(0.005, 0.01));
  EXPECT_EQ(m.losses.count, 2);
  EXPECT_NEAR(m.losses.total_time_s, 3 * kT, 1e-12);
  EXPECT_NEAR(m.contact.t_contact_s, 2 * kT, 1e-12);
}

TEST(Metrics, NeverTouchingGivesNoValues) {
  Synth s;
  for (long k = 0; k < 100; ++k) {
    s.t.push_back(k * kT);
    s.f.push_back(0.0);
    s.fd.push_back(5.0);
  }
  const ForceMetrics m = ComputeForceMetrics(s.t, s.f, s.fd, Cfg(0.05, 0.1));
  EXPECT_TRUE(std::isnan(m.contact.t_contact_s));
  EXPECT_TRUE(std::isnan(m.contact.settling_time_s));
  EXPECT_TRUE(std::isnan(m.contact.rise_time_s));
  EXPECT_EQ(m.contact.overshoot_pct, 0.0);
  EXPECT_NEAR(m.tracking.rmse_N, 5.0, 1e-12);
}

TEST(Metrics, StatsOverAWindow) {
  const std::vector<double> t = {0, 1, 2, 3, 4}, x = {5, 1, 2, 3, 9};
  const SeriesStats s = StatsOver(t, x, Window{1, 4});
  EXPECT_EQ(s.samples, 3u);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 3);
  EXPECT_EQ(s.mean, 2);
  EXPECT_EQ(PeakAbs({-4, 3}), 4);
}

}  // namespace
}  // namespace fb
