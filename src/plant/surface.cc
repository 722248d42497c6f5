#include "plant/surface.h"

#include <cmath>
#include <stdexcept>

#include "core/text.h"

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

const EnumChoice<ProfileType>& SpringPlateParams::ProfileChoice() {
  static const EnumChoice<ProfileType> kChoice =
      ChoiceOf<ProfileType>("profile",
                            {{"plane", ProfileType::kPlane},
                             {"slope", ProfileType::kSlope},
                             {"sine", ProfileType::kSine}},
                            "surface under the path: flat, rising linearly, or sinusoidal");
  return kChoice;
}

const std::string& SpringPlateParams::ProfileName() const {
  return EnumName(ProfileChoice(), profile);
}

std::string CheckTimeConstant(const std::string& key, double timeconst_s, double timestep_s) {
  if (timeconst_s >= 2.0 * timestep_s) return "";
  return key + ": " + NumberText(timeconst_s) +
         " is below 2 * timestep_s = " + NumberText(2.0 * timestep_s) +
         " (MuJoCo would silently clamp it)";
}

std::string CheckSpringPlate(const SpringPlateParams& p, const SectionContext& cx) {
  if (p.stiffness_amplitude_N_per_m >= p.stiffness_N_per_m)
    return "stiffness_amplitude_N_per_m: " + NumberText(p.stiffness_amplitude_N_per_m) +
           " must be below stiffness_N_per_m (" + NumberText(p.stiffness_N_per_m) +
           ") so that k_e(t) stays positive";
  return CheckTimeConstant("contact_timeconst_s", p.contact_timeconst_s, cx.timestep_s);
}

}  // namespace fb
