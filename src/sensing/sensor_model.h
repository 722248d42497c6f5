// The force-sensor model: the limits the paper names for a real sensor.
// Chain per control tick: true force + bias + Gaussian noise -> first-order low-pass ->
// ADC quantisation -> transport delay of whole ticks.
#pragma once

#include <cstdint>
#include <vector>

#include "core/config.h"
#include "core/rng.h"

namespace fb {

struct SensorParams {
  double bias_N = 0.0;
  double noise_std_N = 0.0;   // standard deviation of additive white noise [N]
  double resolution_N = 0.0;  // ADC step [N]; 0 = no quantisation
  double cutoff_Hz = 0.0;     // first-order low-pass corner [Hz]; 0 = no filter
  int delay_ticks = 0;        // transport delay in control ticks

  template <class V>
  void Visit(V& v) {
    v(bias_N, Number("bias_N", -1e3, 1e3, "constant offset added to the force [N]"));
    v(noise_std_N, NonNegative("noise_std_N", "standard deviation of Gaussian noise [N]"));
    v(resolution_N, NonNegative("resolution_N", "ADC quantisation step [N]; 0 = off"));
    v(cutoff_Hz, NonNegative("cutoff_Hz", "first-order low-pass corner frequency [Hz]; 0 = off"));
    v(delay_ticks, Integer("delay_ticks", 0, 10000, "transport delay in whole control ticks"));
  }
};

class SensorModel {
 public:
  // period_s: the sampling period (the control period). Allocates the delay line here.
  SensorModel(const SensorParams& p, double period_s, std::uint64_t seed);

  void Reset();
  // One sample: the measured force for the true force at this tick [N]. Allocates nothing.
  double Sample(double f_true_N) noexcept;

 private:
  SensorParams p_;
  double lp_gain_;  // 1 - exp(-2π f_c T); 1 when the filter is off
  std::uint64_t seed_;
  RngStream rng_;
  double lp_state_ = 0.0;
  bool lp_primed_ = false;
  std::vector<double> delay_line_;
  std::size_t head_ = 0;
};

}  // namespace fb
