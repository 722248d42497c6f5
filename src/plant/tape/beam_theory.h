// Euler-Bernoulli closed forms for the steel tape: the tape workpiece's reach band
// uses them for the deflection it expects under the force, and the validation probes
// (src/validation/tape_probe.h) measure the MuJoCo chain against them.
#pragma once

namespace fb {

// Stiffness k = P / w(a) of a uniform beam (EI [N·m²], length L [m]) under a point load P at
// distance a from the near end, measured at the load point [N/m].
namespace beam {
// Cantilever (near end clamped, far end free): 3EI / a³ (tip: 3EI/L³). L is unused.
double Cantilever(double EI, double L, double a);
// Both ends clamped: 3 E I L³ / (a³ b³), b = L − a (midspan: 192 EI/L³).
double ClampedClamped(double EI, double L, double a);
// Both ends pinned: 3 E I L / (a² b²) (midspan: 48 EI/L³).
double SimplySupported(double EI, double L, double a);
// Near end clamped, far end on a vertical spring k_s [N/m]. With R the spring's force, tip
// compatibility gives w(a)/P = a³/(3EI) − c² / (1/k_s + L³/(3EI)), c = a²(3L − a)/(6EI).
// k_s → 0 is the cantilever, k_s → ∞ the propped cantilever (midspan: 768EI/(7L³)).
double ClampedSpring(double EI, double L, double a, double k_s);
// First bending frequency of the cantilever, 1.8751² √(EI/(ρA L⁴)) / (2π) [Hz].
double CantileverFrequencyHz(double EI, double rho_A, double L);
}  // namespace beam

}  // namespace fb
