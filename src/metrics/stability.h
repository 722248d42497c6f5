// Stability verdict of one run (docs/concepts/metrics.md): a pure function of the recorded force
// series, so a run that never settles is never mistaken for a result.
//
// "Settled" means bounded, not growing and not oscillating by itself, not "error near zero":
// a controller following a moving surface (the sine profile, the moving tape support) keeps a
// force error at the disturbance's frequency, and that is a result. The criterion separates
// the two by frequency. Over the tracking window, the force error Δf = f − f_d is split into
// a slow part (its centred moving average over detrend_s) and the residual r = Δf − slow part,
// which holds what the loop does by itself: a limit cycle, a growing oscillation, chatter.
// The first and the last segment_fraction of the tracking window are compared:
//
//   A = √2 · rms(r) over a segment  (the amplitude of a sine with that rms)
//   A_min = oscillation_pct % of f_d (mean f_d over the end segment)
//   n = sign changes of r in the end segment, counted with hysteresis ±A_min/2
//
//   unstable     the force is not finite; or contact is lost (a drop below the contact
//                threshold) at least contact_losses times inside the tracking window, or
//                lost there and not regained by the window's last sample; or
//                A_end ≥ A_min, n ≥ 2·min_cycles and A_end ≥ growth_ratio · A_start
//                (an oscillation that grows)
//   oscillating  A_end ≥ A_min and n ≥ 2·min_cycles (a sustained oscillation, not growing)
//   settled      otherwise
//   undetermined a segment holds less than one detrend window of samples whose whole
//                averaging window was recorded (a short tracking window, or a run that ended
//                before its tracking window did)
//
// The defaults separate what the shipped suites show: the residual of a settled run (sensor
// noise seen through the loop) stays well below A_min = 1 % of f_d, a fifth of the default
// settling band, while the slider's Coulomb-friction limit cycle under AHI at a large σ lies
// above it (docs/concepts/metrics.md). detrend_s = 0.25 s passes oscillations above about 2 Hz
// into r (fully from 4 Hz, the average's first null) and keeps the suites' disturbances (sine
// surface 0.5 Hz, k_e 0.25 Hz, moving support 0.1 Hz) in the slow part, of which r keeps under
// 3 %. The error envelope max|Δf| per segment and whether the end segment stayed inside the
// settling band are reported as evidence, not judged: a tracked disturbance legitimately leaves
// the band (HI on the sine surface) or grows along the path (HI on the tape as the roller nears
// the moving support).
#pragma once

#include <string>
#include <vector>

#include "core/config.h"
#include "core/ticks.h"
#include "metrics/force_metrics.h"

namespace fb {

enum class Verdict { kSettled, kOscillating, kUnstable, kUndetermined };
const char* VerdictName(Verdict v);  // "settled", "oscillating", "unstable", "undetermined"

// Thresholds of the criterion, declared as the stability_* keys of the scenario's /metrics
// section (MetricsParams includes them).
struct StabilityConfig {
  double detrend_s = 0.25;         // moving-average window that defines the slow part [s]
  double segment_fraction = 0.25;  // start and end segments, fraction of the tracking window
  double oscillation_pct = 1.0;    // A_min, % of f_d
  int min_cycles = 3;              // full cycles of r in the end segment for an oscillation
  double growth_ratio = 2.0;       // A_end / A_start beyond which an oscillation grows
  int contact_losses = 2;          // drops while tracking that make a run unstable

  template <class V>
  void Visit(V& v) {
    v(detrend_s, Positive("stability_detrend_s",
                          "stability: moving-average window; the force error minus its average "
                          "is what the loop does by itself"));
    v(segment_fraction,
      Number("stability_segment_fraction", 0.01, 0.5,
             "stability: start and end segments compared, fraction of the tracking window"));
    v(oscillation_pct, Positive("stability_oscillation_pct",
                                "stability: oscillation amplitude that counts, % of f_d"));
    v(min_cycles, Integer("stability_min_cycles", 1, 1000,
                          "stability: full cycles in the end segment that make an oscillation"));
    v(growth_ratio,
      Number("stability_growth_ratio", 1.0, 1e6,
             "stability: end/start oscillation amplitude beyond which it grows (unstable)"));
    v(contact_losses, Integer("stability_contact_losses", 1, 1000000,
                              "stability: contact losses while tracking that make a run unstable"));
  }
};

struct Stability {
  Verdict verdict = Verdict::kUndetermined;
  std::string reason;                   // one line: which rule decided, with its numbers
  Window start, end;                    // the segments compared [s]
  double envelope_start_N = kNoValue;   // max |Δf| over the start segment
  double envelope_end_N = kNoValue;     // max |Δf| over the end segment
  double amplitude_start_N = kNoValue;  // A over the start segment
  double amplitude_end_N = kNoValue;    // A over the end segment
  double amplitude_min_N = kNoValue;    // A_min
  double growth = kNoValue;             // A_end / A_start
  int sign_changes = 0;                 // n
  double frequency_Hz = kNoValue;       // n / 2 / end segment duration
  int contact_losses = 0;               // drops below the threshold inside the tracking window
  bool within_band_at_end = false;      // |Δf| ≤ band·f_d at every sample of the end segment
};

// t, f (true force) and f_d have the same length; windows, threshold, band and period as in
// ComputeForceMetrics.
Stability ComputeStability(const std::vector<double>& t, const std::vector<double>& f,
                           const std::vector<double>& f_d, const MetricsConfig& cfg,
                           const StabilityConfig& sc = {});

// The samples of the start and end segments the verdict can use, those whose whole averaging
// window was recorded, and how many each segment needs (one averaging window, 2h + 1): with
// fewer in either, the verdict is undetermined. t: the sample times of the series.
struct JudgedSamples {
  std::size_t start = 0, end = 0, needed = 0;
  bool Enough() const { return start >= needed && end >= needed; }
};
JudgedSamples CountJudgedSamples(const std::vector<double>& t, const MetricsConfig& cfg,
                                 const StabilityConfig& sc = {});

// The fewest ticks n a run needs for a verdict (samples t_k = k·period_s, k < n) when its
// tracking window starts at tracking_from_s and lasts to the end of the run, by
// CountJudgedSamples itself; 0 when no length gives one.
Tick ShortestJudgedTicks(double tracking_from_s, double period_s, const StabilityConfig& sc = {});

}  // namespace fb
