#include "sensing/sensor_model.h"

#include <cmath>

namespace fb {

SensorModel::SensorModel(const SensorParams& p, double period_s, std::uint64_t seed)
    : p_(p),
      lp_gain_(p.cutoff_Hz > 0.0 ? 1.0 - std::exp(-2.0 * M_PI * p.cutoff_Hz * period_s) : 1.0),
      seed_(seed),
      delay_line_(static_cast<std::size_t>(p.delay_ticks) + 1, 0.0) {
  Reset();
}

void SensorModel::Reset() {
  rng_.Reseed(seed_, "sensor/noise");
  lp_state_ = 0.0;
  lp_primed_ = false;
  std::fill(delay_line_.begin(), delay_line_.end(), 0.0);
  head_ = 0;
}

double SensorModel::Sample(double f_true_N) noexcept {
  double y = f_true_N + p_.bias_N;
  if (p_.noise_std_N > 0.0) y += p_.noise_std_N * rng_.Normal();
  // The filter starts at the first sample, not at zero, so it adds no start-up transient.
  if (!lp_primed_) {
    lp_state_ = y;
    lp_primed_ = true;
  } else {
    lp_state_ += lp_gain_ * (y - lp_state_);
  }
  y = lp_state_;
  if (p_.resolution_N > 0.0) y = p_.resolution_N * std::round(y / p_.resolution_N);
  // Ring buffer of delay+1 slots: write now, read the slot written delay ticks ago.
  delay_line_[head_] = y;
  const std::size_t n = delay_line_.size();
  const std::size_t read = (head_ + 1) % n;
  head_ = read;
  return delay_line_[read];
}

}  // namespace fb
