// The moments of a run a reader wants to see: first contact, the peak force (the
// overshoot), the start of tracking, the largest tracking error and the end. Found online, one
// sample at a time, so the runner can keep just the few states it will render afterwards; the
// ticks are those of the metrics of force_metrics.h (same windows, same threshold, the first
// sample where a maximum is reached), which a test checks.
#pragma once

#include <array>
#include <cstddef>

#include "core/ticks.h"
#include "metrics/force_metrics.h"

namespace fb {

enum class KeyMoment { kFirstContact, kPeakForce, kTrackingStart, kLargestError, kEnd };
inline constexpr std::size_t kKeyMoments = 5;

// "first_contact", "peak_force", "tracking_start", "largest_error", "end": file names.
const char* KeyMomentName(KeyMoment m);
// "first contact", "peak force", ...: for people.
const char* KeyMomentLabel(KeyMoment m);

class KeyMomentTracker {
 public:
  explicit KeyMomentTracker(const MetricsConfig& cfg) : cfg_(cfg) { ticks_.fill(-1); }

  // Takes sample k (k = 0, 1, ... in order) of the true force f and the desired force f_d at
  // time t. Returns the moments whose tick is now k (bit i for KeyMoment i): the caller keeps
  // the state of tick k for each of them. kEnd is always in: the last sample is the end.
  unsigned Observe(Tick k, double t, double f, double f_d);

  // The tick of moment m, or -1 when the run had none (no contact, no tracking window).
  Tick TickOf(KeyMoment m) const { return ticks_[static_cast<std::size_t>(m)]; }

 private:
  MetricsConfig cfg_;
  std::array<Tick, kKeyMoments> ticks_;
  double peak_N_ = 0.0;     // the largest force in the contact window so far
  double max_err_N_ = 0.0;  // the largest |f - f_d| in the tracking window so far
};

}  // namespace fb
