#include "plant/surface.h"

#include <cmath>
#include <stdexcept>

namespace fb {

double SpringStiffness::At(double t_s) const {
  return mean_N_per_m + amplitude_N_per_m * std::sin(frequency_rad_per_s * t_s);
}

double SurfaceProfile::HeightAt(double x_m) const {
  const double s = x_m - start_x_m;
  switch (type) {
    case ProfileType::kPlane:
      return 0.0;
    case ProfileType::kSlope:
      return grade * s;
    case ProfileType::kSine:
      return amplitude_m * std::sin(2.0 * M_PI * s / wavelength_m);
  }
  return 0.0;
}

ProfileType ParseProfile(const std::string& name) {
  if (name == "plane") return ProfileType::kPlane;
  if (name == "slope") return ProfileType::kSlope;
  if (name == "sine") return ProfileType::kSine;
  throw std::logic_error("unknown profile " + name);
}

SpringStiffness SpringStiffnessFrom(const ParamValues& w) {
  SpringStiffness k;
  k.mean_N_per_m = w.Num("stiffness_N_per_m");
  k.amplitude_N_per_m = w.Num("stiffness_amplitude_N_per_m");
  k.frequency_rad_per_s = w.Num("stiffness_frequency_rad_per_s");
  return k;
}

SurfaceProfile SurfaceProfileFrom(const ParamValues& w, double start_x_m) {
  SurfaceProfile p;
  p.type = ParseProfile(w.Choice("profile"));
  p.start_x_m = start_x_m;
  p.grade = w.Num("slope_grade");
  p.amplitude_m = w.Num("sine_amplitude_m");
  p.wavelength_m = w.Num("sine_wavelength_m");
  return p;
}

}  // namespace fb
