#include "metrics/key_moments.h"

#include <cmath>

namespace fb {

namespace {

// File name and label of each moment, in KeyMoment order.
constexpr const char* kNames[kKeyMoments][2] = {{"first_contact", "first contact"},
                                                {"peak_force", "peak force"},
                                                {"tracking_start", "tracking start"},
                                                {"largest_error", "largest error"},
                                                {"end", "end"}};

}  // namespace

const char* KeyMomentName(KeyMoment m) { return kNames[static_cast<std::size_t>(m)][0]; }
const char* KeyMomentLabel(KeyMoment m) { return kNames[static_cast<std::size_t>(m)][1]; }

unsigned KeyMomentTracker::Observe(Tick k, double t, double f, double f_d) {
  unsigned now = 0;
  auto take = [&](KeyMoment m) {
    ticks_[static_cast<std::size_t>(m)] = k;
    now |= 1u << static_cast<unsigned>(m);
  };
  // As ComputeForceMetrics: t_contact_s is the first sample above the threshold; the peak is
  // the largest force in the contact window (its first sample); the tracking error is |f - f_d|
  // over the tracking window. NaN samples are passed over, as std::max passes them there.
  if (TickOf(KeyMoment::kFirstContact) < 0 && f > cfg_.contact_threshold_N)
    take(KeyMoment::kFirstContact);
  if (cfg_.contact.Contains(t) && !std::isnan(f) &&
      (TickOf(KeyMoment::kPeakForce) < 0 || f > peak_N_)) {
    peak_N_ = f;
    take(KeyMoment::kPeakForce);
  }
  if (cfg_.tracking.Contains(t)) {
    const double e = std::fabs(f - f_d);
    if (TickOf(KeyMoment::kTrackingStart) < 0) take(KeyMoment::kTrackingStart);
    if (!std::isnan(e) && (TickOf(KeyMoment::kLargestError) < 0 || e > max_err_N_)) {
      max_err_N_ = e;
      take(KeyMoment::kLargestError);
    }
  }
  take(KeyMoment::kEnd);
  return now;
}

}  // namespace fb
