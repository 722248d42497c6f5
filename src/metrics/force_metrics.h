// Metrics of one force series (docs/concepts/metrics.md): pure functions of the recorded samples.
// Times are sample times t_k [s]; a sample belongs to a window [t0, t1) when t0 <= t_k < t1.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace fb {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct Window {
  double t0_s = 0.0;
  double t1_s = 0.0;
  bool Contains(double t) const { return t >= t0_s && t < t1_s; }
};

struct MetricsConfig {
  double contact_threshold_N = 0.5;  // the defaults of /metrics (metrics_params.h)
  double settling_band_pct = 5.0;
  Window contact;   // approach and contact stage
  Window tracking;  // tracking stage after the settling allowance
  double period_s = 0.004;
};

struct ContactMetrics {
  double t_contact_s = kNoValue;      // first sample above the threshold (whole run)
  double peak_force_N = kNoValue;     // max force in the contact window
  double overshoot_pct = kNoValue;    // max(0, (peak − f_d)/f_d)·100, f_d at the window's end
  double rise_time_s = kNoValue;      // first 10 % to first 90 % of f_d crossing
  double settling_time_s = kNoValue;  // from t_contact until it stays within ±band of f_d
};

struct TrackingMetrics {
  double rmse_N = kNoValue;
  double mae_N = kNoValue;
  double max_abs_err_N = kNoValue;
  double mean_err_N = kNoValue;  // mean of f − f_d (negative: too little force)
  double iae_N_s = kNoValue;     // Σ|f − f_d|·T
  std::size_t samples = 0;
};

struct ContactLossMetrics {
  int count = 0;              // drops below the threshold after the first contact
  double total_time_s = 0.0;  // time spent below it after the first contact
};

struct ForceMetrics {
  ContactMetrics contact;
  TrackingMetrics tracking;
  ContactLossMetrics losses;
};

// t, f and f_d have the same length (f_d is the desired force at each sample).
ForceMetrics ComputeForceMetrics(const std::vector<double>& t, const std::vector<double>& f,
                                 const std::vector<double>& f_d, const MetricsConfig& cfg);

struct SeriesStats {
  double min = kNoValue, mean = kNoValue, max = kNoValue;
  std::size_t samples = 0;
};
SeriesStats StatsOver(const std::vector<double>& t, const std::vector<double>& x, const Window& w);

// Contact losses counted at the samples inside w (after the series' first contact): a drop is
// a sample at or below the threshold right after one above it.
ContactLossMetrics ContactLossesIn(const std::vector<double>& t, const std::vector<double>& f,
                                   const MetricsConfig& cfg, const Window& w);

// Largest |x| over the whole series (0 for an empty one).
double PeakAbs(const std::vector<double>& x);

}  // namespace fb
