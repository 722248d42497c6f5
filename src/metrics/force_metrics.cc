#include "metrics/force_metrics.h"

#include <algorithm>
#include <cmath>

namespace fb {
namespace {

ContactMetrics Contact(const std::vector<double>& t, const std::vector<double>& f,
                       const std::vector<double>& f_d, const MetricsConfig& cfg) {
  ContactMetrics c;
  const std::size_t n = t.size();
  for (std::size_t k = 0; k < n; ++k)
    if (f[k] > cfg.contact_threshold_N) {
      c.t_contact_s = t[k];
      break;
    }
  // The target of the contact stage: f_d at the last sample of the window.
  std::size_t first = n, last = n;
  for (std::size_t k = 0; k < n; ++k)
    if (cfg.contact.Contains(t[k])) {
      if (first == n) first = k;
      last = k;
    }
  if (first == n) return c;
  const double target = f_d[last];
  double peak = -std::numeric_limits<double>::infinity();
  for (std::size_t k = first; k <= last; ++k) peak = std::max(peak, f[k]);
  c.peak_force_N = peak;
  c.overshoot_pct = std::max(0.0, (peak - target) / target) * 100.0;

  double t10 = kNoValue, t90 = kNoValue;
  for (std::size_t k = first; k <= last; ++k) {
    if (std::isnan(t10) && f[k] >= 0.1 * target) t10 = t[k];
    if (std::isnan(t90) && f[k] >= 0.9 * target) {
      t90 = t[k];
      break;
    }
  }
  if (!std::isnan(t10) && !std::isnan(t90)) c.rise_time_s = t90 - t10;

  // Settled from the sample after the last one outside the band (if the window ends inside).
  const double band = cfg.settling_band_pct / 100.0 * target;
  if (!std::isnan(c.t_contact_s) && std::fabs(f[last] - target) <= band) {
    std::size_t k = last;
    while (k > first && std::fabs(f[k - 1] - target) <= band) --k;
    c.settling_time_s = std::max(0.0, t[k] - c.t_contact_s);
  }
  return c;
}

TrackingMetrics Tracking(const std::vector<double>& t, const std::vector<double>& f,
                         const std::vector<double>& f_d, const MetricsConfig& cfg) {
  TrackingMetrics m;
  double sq = 0.0, abs_sum = 0.0, sum = 0.0, max_abs = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!cfg.tracking.Contains(t[k])) continue;
    const double e = f[k] - f_d[k];
    sq += e * e;
    abs_sum += std::fabs(e);
    sum += e;
    max_abs = std::max(max_abs, std::fabs(e));
    ++m.samples;
  }
  if (m.samples == 0) return m;
  const double n = static_cast<double>(m.samples);
  m.rmse_N = std::sqrt(sq / n);
  m.mae_N = abs_sum / n;
  m.mean_err_N = sum / n;
  m.max_abs_err_N = max_abs;
  m.iae_N_s = abs_sum * cfg.period_s;
  return m;
}

}  // namespace

ForceMetrics ComputeForceMetrics(const std::vector<double>& t, const std::vector<double>& f,
                                 const std::vector<double>& f_d, const MetricsConfig& cfg) {
  ForceMetrics m;
  m.contact = Contact(t, f, f_d, cfg);
  m.tracking = Tracking(t, f, f_d, cfg);
  const double inf = std::numeric_limits<double>::infinity();
  m.losses = ContactLossesIn(t, f, cfg, Window{-inf, inf});
  return m;
}

SeriesStats StatsOver(const std::vector<double>& t, const std::vector<double>& x, const Window& w) {
  SeriesStats s;
  double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!w.Contains(t[k])) continue;
    sum += x[k];
    lo = std::min(lo, x[k]);
    hi = std::max(hi, x[k]);
    ++s.samples;
  }
  if (s.samples == 0) return s;
  s.min = lo;
  s.max = hi;
  s.mean = sum / static_cast<double>(s.samples);
  return s;
}

ContactLossMetrics ContactLossesIn(const std::vector<double>& t, const std::vector<double>& f,
                                   const MetricsConfig& cfg, const Window& w) {
  ContactLossMetrics l;
  bool touched = false, in_contact = false;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const bool above = f[k] > cfg.contact_threshold_N;
    if (!touched) {
      touched = in_contact = above;
      continue;
    }
    if (w.Contains(t[k])) {
      if (in_contact && !above) ++l.count;
      if (!above) l.total_time_s += cfg.period_s;
    }
    in_contact = above;
  }
  return l;
}

double PeakAbs(const std::vector<double>& x) {
  double p = 0.0;
  for (double v : x) p = std::max(p, std::fabs(v));
  return p;
}

}  // namespace fb
