// The sensor model chain: bias, Gaussian noise, low-pass, quantisation, delay.
#include "sensing/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fb {
namespace {

constexpr double kT = 0.004;

TEST(SensorModel, IdealSensorPassesTheForceThrough) {
  SensorModel s(SensorParams{}, kT, 1);
  for (double f : {0.0, 1.5, 30.0, -2.0}) EXPECT_EQ(s.Sample(f), f);
}

TEST(SensorModel, BiasIsAdded) {
  SensorParams p;
  p.bias_N = 0.7;
  SensorModel s(p, kT, 1);
  EXPECT_DOUBLE_EQ(s.Sample(10.0), 10.7);
}

TEST(SensorModel, NoiseHasTheStatedStandardDeviationAndZeroMean) {
  SensorParams p;
  p.noise_std_N = 0.2;
  SensorModel s(p, kT, 42);
  const int n = 200000;
  double sum = 0.0, sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double e = s.Sample(5.0) - 5.0;
    sum += e;
    sq += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  std::printf("noise: mean %.5f N, std %.5f N (stated 0.2)\n", mean, sd);
  EXPECT_NEAR(mean, 0.0, 0.005);     // 5 standard errors (0.2/sqrt(n) = 4.5e-4) is 0.0023
  EXPECT_NEAR(sd, 0.2, 0.2 * 0.01);  // within 1 %
}

TEST(SensorModel, QuantisesToTheAdcStep) {
  SensorParams p;
  p.resolution_N = 0.05;
  SensorModel s(p, kT, 1);
  EXPECT_DOUBLE_EQ(s.Sample(1.01), 1.0);
  EXPECT_DOUBLE_EQ(s.Sample(1.03), 1.05);
  EXPECT_DOUBLE_EQ(s.Sample(-0.07), -0.05);
}

TEST(SensorModel, LowPassReaches63PercentAfterOneTimeConstant) {
  SensorParams p;
  p.cutoff_Hz = 10.0;  // τ = 1/(2π·10) = 15.9 ms ≈ 3.98 ticks
  SensorModel s(p, kT, 1);
  s.Sample(0.0);  // primes the filter at 0
  const double tau = 1.0 / (2.0 * M_PI * p.cutoff_Hz);
  double y = 0.0;
  const int ticks = 40;
  for (int k = 1; k <= ticks; ++k) y = s.Sample(1.0);
  // Discrete exact response to a step: 1 − exp(−k T/τ).
  EXPECT_NEAR(y, 1.0 - std::exp(-ticks * kT / tau), 1e-12);
  SensorModel s2(p, kT, 1);
  s2.Sample(0.0);
  for (int k = 1; k <= 4; ++k) y = s2.Sample(1.0);
  EXPECT_NEAR(y, 1.0 - std::exp(-1.0 * 4 * kT / tau), 1e-12);
  EXPECT_NEAR(y, 0.63, 0.02);
}

TEST(SensorModel, DelayIsWholeTicks) {
  SensorParams p;
  p.delay_ticks = 3;
  SensorModel s(p, kT, 1);
  std::vector<double> out;
  for (int k = 0; k < 8; ++k) out.push_back(s.Sample(k + 1.0));
  const std::vector<double> expected = {0, 0, 0, 1, 2, 3, 4, 5};
  EXPECT_EQ(out, expected);
}

TEST(SensorModel, SameSeedSameNoiseDifferentSeedDifferentNoise) {
  SensorParams p;
  p.noise_std_N = 0.1;
  SensorModel a(p, kT, 7), b(p, kT, 7), c(p, kT, 8);
  bool any_diff = false;
  for (int k = 0; k < 100; ++k) {
    const double va = a.Sample(1.0), vb = b.Sample(1.0), vc = c.Sample(1.0);
    EXPECT_EQ(va, vb);
    any_diff |= va != vc;
  }
  EXPECT_TRUE(any_diff);
  // Reset replays the stream.
  a.Reset();
  SensorModel fresh(p, kT, 7);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(a.Sample(2.0), fresh.Sample(2.0));
}

}  // namespace
}  // namespace fb
