// The scenario's /metrics section: the windows and thresholds of the metrics and of the
// stability verdict (docs/concepts/metrics.md), declared once.
#pragma once

#include "core/config.h"
#include "metrics/stability.h"

namespace fb {

struct MetricsParams {
  double contact_threshold_N = MetricsConfig{}.contact_threshold_N;
  double settling_band_pct = MetricsConfig{}.settling_band_pct;
  double settling_allowance_s = 0.5;
  StabilityConfig stability;

  template <class V>
  void Visit(V& v) {
    v(contact_threshold_N,
      Positive("contact_threshold_N", "force above which the tool is in contact"));
    v(settling_band_pct,
      Number("settling_band_pct", 0.01, 100.0, "settling band around f_d, % of f_d"));
    v(settling_allowance_s, NonNegative("settling_allowance_s",
                                        "tracking window starts this long after tracking_start_s"));
    stability.Visit(v);
  }
};

}  // namespace fb
