#include "metrics/stability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fb {
namespace {

// Residual statistics over the samples of one segment whose whole averaging window
// [k − h, k + h] lies inside the series.
struct Segment {
  double sum_sq = 0.0;
  std::size_t samples = 0;  // evaluable samples
  double envelope = 0.0;    // max |Δf| over every sample of the segment
  double f_d_sum = 0.0;
  std::size_t all = 0;
  bool within_band = true;
  double Amplitude() const {
    return samples > 0 ? std::sqrt(2.0 * sum_sq / static_cast<double>(samples)) : kNoValue;
  }
};

std::string Format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c);
  return buf;
}

// Half-width h of the centred moving average, in samples; bounded so that the conversion is
// defined for any declared detrend_s (no series is near that long).
std::size_t HalfWindow(const StabilityConfig& sc, double period_s) {
  const double h = std::round(sc.detrend_s / period_s / 2.0);
  return static_cast<std::size_t>(std::min(std::max(1.0, h), 1e15));
}

// The first and last segment_fraction of the tracking window.
void Segments(const Window& w, const StabilityConfig& sc, Window* start, Window* end) {
  const double len = (w.t1_s - w.t0_s) * sc.segment_fraction;
  *start = Window{w.t0_s, w.t0_s + len};
  *end = Window{w.t1_s - len, w.t1_s};
}

// Sample k of n has its whole averaging window [k - h, k + h] inside the series.
bool WholeWindow(std::size_t k, std::size_t n, std::size_t h) { return k >= h && k + h < n; }

// The judged samples of a series of n samples whose times time(k) do not decrease: those of
// each segment [t0, t1), found by bisection, that have their whole averaging window. The one
// count of both the verdict (the recorded times) and ShortestJudgedTicks (t_k = k·T).
template <class Time>
JudgedSamples Count(std::size_t n, const Time& time, const MetricsConfig& cfg,
                    const StabilityConfig& sc) {
  const std::size_t h = HalfWindow(sc, cfg.period_s);
  // The first sample at or after x.
  const auto first = [&](double x) {
    std::size_t lo = 0, hi = n;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (time(mid) < x)
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo;
  };
  // Samples k of [w.t0, w.t1) with h <= k < n - h.
  const auto judged = [&](const Window& w) -> std::size_t {
    if (n < 2 * h + 1) return 0;
    const std::size_t from = std::max(first(w.t0_s), h), to = std::min(first(w.t1_s), n - h);
    return to > from ? to - from : 0;
  };
  Window a, b;
  Segments(cfg.tracking, sc, &a, &b);
  JudgedSamples js;
  js.needed = 2 * h + 1;
  js.start = judged(a);
  js.end = judged(b);
  return js;
}

}  // namespace

JudgedSamples CountJudgedSamples(const std::vector<double>& t, const MetricsConfig& cfg,
                                 const StabilityConfig& sc) {
  return Count(
      t.size(), [&t](std::size_t k) { return t[k]; }, cfg, sc);
}

Tick ShortestJudgedTicks(double tracking_from_s, double period_s, const StabilityConfig& sc) {
  if (!(period_s > 0.0) || !std::isfinite(tracking_from_s) || tracking_from_s < 0.0) return 0;
  const double h = static_cast<double>(HalfWindow(sc, period_s));
  // The end segment holds about len/T samples, h of them without their whole window, and needs
  // 2h + 1: no run shorter than t0 + 3h·T/fraction can do; one of t0 + (3h + 3)·T/fraction
  // (the start segment short of h samples too) always does.
  const double lo_s = tracking_from_s + 3.0 * h * period_s / sc.segment_fraction;
  const double hi_s = tracking_from_s + (3.0 * h + 3.0) * period_s / sc.segment_fraction;
  const Tick lo = std::max<Tick>(1, static_cast<Tick>(std::floor(lo_s / period_s)) - 1);
  const Tick hi = static_cast<Tick>(std::ceil(hi_s / period_s)) + 2;
  const auto time = [period_s](std::size_t k) { return TickTime(static_cast<Tick>(k), period_s); };
  for (Tick n = lo; n <= hi; ++n) {
    MetricsConfig cfg;
    cfg.period_s = period_s;
    cfg.tracking = Window{tracking_from_s, TickTime(n, period_s)};
    if (!(cfg.tracking.t0_s < cfg.tracking.t1_s)) continue;
    if (Count(static_cast<std::size_t>(n), time, cfg, sc).Enough()) return n;
  }
  return 0;
}

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kSettled:
      return "settled";
    case Verdict::kOscillating:
      return "oscillating";
    case Verdict::kUnstable:
      return "unstable";
    case Verdict::kUndetermined:
      return "undetermined";
  }
  return "?";
}

Stability ComputeStability(const std::vector<double>& t, const std::vector<double>& f,
                           const std::vector<double>& f_d, const MetricsConfig& cfg,
                           const StabilityConfig& sc) {
  Stability s;
  const Window& w = cfg.tracking;
  Segments(w, sc, &s.start, &s.end);
  const std::size_t n = t.size();

  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(f[k]) || !std::isfinite(f_d[k])) {
      s.verdict = Verdict::kUnstable;
      s.reason = Format("the force is not finite at t = %g s", t[k]);
      return s;
    }
  s.contact_losses = ContactLossesIn(t, f, cfg, w).count;

  // Centred moving average of Δf over 2h + 1 samples, from prefix sums.
  const std::size_t h = HalfWindow(sc, cfg.period_s);
  std::vector<double> sum(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) sum[k + 1] = sum[k] + (f[k] - f_d[k]);
  const double width = static_cast<double>(2 * h + 1);

  Segment a, b;
  const double band = cfg.settling_band_pct / 100.0;
  std::vector<double> r_end;  // residual over the end segment, for the sign changes
  r_end.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const bool in_a = s.start.Contains(t[k]), in_b = s.end.Contains(t[k]);
    if (!in_a && !in_b) continue;
    const double e = f[k] - f_d[k];
    for (Segment* g : {in_a ? &a : nullptr, in_b ? &b : nullptr}) {
      if (!g) continue;
      g->envelope = std::max(g->envelope, std::fabs(e));
      g->f_d_sum += f_d[k];
      ++g->all;
      if (std::fabs(e) > band * std::fabs(f_d[k])) g->within_band = false;
      if (!WholeWindow(k, n, h)) continue;
      const double r = e - (sum[k + h + 1] - sum[k - h]) / width;
      g->sum_sq += r * r;
      ++g->samples;
      if (g == &b) r_end.push_back(r);
    }
  }
  if (a.all > 0) s.envelope_start_N = a.envelope;
  if (b.all > 0) {
    s.envelope_end_N = b.envelope;
    s.within_band_at_end = b.within_band;
  }
  s.amplitude_start_N = a.Amplitude();
  s.amplitude_end_N = b.Amplitude();

  const JudgedSamples judged = CountJudgedSamples(t, cfg, sc);
  if (b.all > 0) {
    const double f_d_end = std::fabs(b.f_d_sum / static_cast<double>(b.all));
    s.amplitude_min_N = sc.oscillation_pct / 100.0 * f_d_end;
  }
  if (b.samples > 0) {
    const double hyst = s.amplitude_min_N / 2.0;
    int side = 0;
    for (double r : r_end) {
      const int now = r > hyst ? 1 : (r < -hyst ? -1 : 0);
      if (now != 0 && side != 0 && now != side) ++s.sign_changes;
      if (now != 0) side = now;
    }
    s.frequency_Hz = s.sign_changes / 2.0 / (static_cast<double>(b.samples) * cfg.period_s);
  }
  if (a.samples > 0 && b.samples > 0 && s.amplitude_start_N > 0.0)
    s.growth = s.amplitude_end_N / s.amplitude_start_N;

  if (s.contact_losses >= sc.contact_losses) {
    s.verdict = Verdict::kUnstable;
    s.reason = Format("contact lost %g times while tracking", s.contact_losses);
    return s;
  }
  // A run that bounced off the surface and stayed off leaves no residual to judge (the error
  // is a constant -f_d) but has not settled: the last tracking sample decides.
  std::size_t last = n;
  for (std::size_t k = 0; k < n; ++k)
    if (w.Contains(t[k])) last = k;
  if (s.contact_losses >= 1 && last < n && !(f[last] > cfg.contact_threshold_N)) {
    s.verdict = Verdict::kUnstable;
    s.reason = Format("contact lost while tracking and not regained by t = %g s", t[last]);
    return s;
  }
  if (!judged.Enough()) {
    s.verdict = Verdict::kUndetermined;
    if (!(w.t0_s < w.t1_s)) {
      s.reason = "the tracking window is empty: the run ends before it starts";
      return s;
    }
    s.reason = Format("the tracking window holds too little of the run to judge (%g s)",
                      static_cast<double>(std::min(judged.start, judged.end)) * cfg.period_s);
    // A series that reached the window's end was too short; one that did not ended early.
    if (n > 0 && t[n - 1] + 1.5 * cfg.period_s < w.t1_s) {
      s.reason += Format(": the run ended at t = %g s, before its tracking window did", t[n - 1]);
    } else if (const Tick need = ShortestJudgedTicks(w.t0_s, cfg.period_s, sc); need > 0) {
      s.reason += Format("; a verdict needs duration_s >= %g s", TickTime(need, cfg.period_s));
    }
    return s;
  }
  const bool oscillates =
      s.amplitude_end_N >= s.amplitude_min_N && s.sign_changes >= 2 * sc.min_cycles;
  const bool grows = s.amplitude_end_N >= sc.growth_ratio * s.amplitude_start_N;
  if (oscillates && grows) {
    s.verdict = Verdict::kUnstable;
    s.reason = Format("an oscillation grows from %.3g N to %.3g N at %.3g Hz", s.amplitude_start_N,
                      s.amplitude_end_N, s.frequency_Hz);
  } else if (oscillates) {
    s.verdict = Verdict::kOscillating;
    s.reason =
        Format("a sustained oscillation of %.3g N (%.3g %% of f_d) at %.3g Hz", s.amplitude_end_N,
               sc.oscillation_pct * s.amplitude_end_N / s.amplitude_min_N, s.frequency_Hz);
  } else {
    s.verdict = Verdict::kSettled;
    s.reason = Format("oscillation %.3g N below %.3g N, contact held", s.amplitude_end_N,
                      s.amplitude_min_N);
  }
  return s;
}

}  // namespace fb
