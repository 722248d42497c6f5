// Tick arithmetic: time is an integer tick count k; t_k = k * T is computed, never accumulated.
#pragma once

#include <cmath>
#include <cstdint>

namespace fb {

using Tick = std::int64_t;

// t_k [s] for tick k with control period T [s].
inline double TickTime(Tick k, double period_s) { return static_cast<double>(k) * period_s; }

// The whole number n with n * small == big within a relative 1e-9, or 0 if there is none.
inline std::int64_t ExactRatio(double big, double small) {
  if (!(small > 0.0) || !(big > 0.0)) return 0;
  const double r = big / small;
  const double n = std::round(r);
  if (n < 1.0 || std::fabs(r - n) > 1e-9 * n) return 0;
  return static_cast<std::int64_t>(n);
}

// Number of ticks covering duration_s (rounded to the nearest whole tick).
inline Tick TicksIn(double duration_s, double period_s) {
  return static_cast<Tick>(std::llround(duration_s / period_s));
}

}  // namespace fb
