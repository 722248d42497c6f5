#include "plant/tape/beam_theory.h"

#include <cmath>

namespace fb {
namespace beam {

double Cantilever(double EI, double /*L*/, double a) { return 3.0 * EI / (a * a * a); }

double ClampedClamped(double EI, double L, double a) {
  const double b = L - a;
  return 3.0 * EI * L * L * L / (a * a * a * b * b * b);
}

double SimplySupported(double EI, double L, double a) {
  const double b = L - a;
  return 3.0 * EI * L / (a * a * b * b);
}

double ClampedSpring(double EI, double L, double a, double k_s) {
  const double c = a * a * (3.0 * L - a) / (6.0 * EI);
  const double tip = L * L * L / (3.0 * EI);
  const double compliance = a * a * a / (3.0 * EI) - c * c * k_s / (1.0 + k_s * tip);
  return 1.0 / compliance;
}

double CantileverFrequencyHz(double EI, double rho_A, double L) {
  constexpr double kBeta1L = 1.87510407;
  return kBeta1L * kBeta1L * std::sqrt(EI / (rho_A * L * L * L * L)) / (2.0 * M_PI);
}

}  // namespace beam
}  // namespace fb
