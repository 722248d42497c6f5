// The spring-mounted surface of paper §IV: stiffness k_e(t) (eq. 47) and the surface profile
// under the path. Pure functions, no MuJoCo.
#pragma once

#include <string>

#include "core/params.h"

namespace fb {

struct SpringStiffness {
  double mean_N_per_m = 4000.0;
  double amplitude_N_per_m = 200.0;
  double frequency_rad_per_s = 1.5707963267948966;  // π/2
  // k_e(t) = mean + amplitude sin(ω t) [N/m]
  double At(double t_s) const;
};

enum class ProfileType { kPlane, kSlope, kSine };

struct SurfaceProfile {
  ProfileType type = ProfileType::kPlane;
  double start_x_m = 0.0;    // where the path starts; the profile is 0 there
  double grade = 0.0;        // slope: rise per metre of path
  double amplitude_m = 0.0;  // sine
  double wavelength_m = 0.1;
  // Height of the surface above its nominal position at path coordinate x [m].
  double HeightAt(double x_m) const;
};

ProfileType ParseProfile(const std::string& name);  // "plane" | "slope" | "sine"

SpringStiffness SpringStiffnessFrom(const ParamValues& workpiece);
SurfaceProfile SurfaceProfileFrom(const ParamValues& workpiece, double start_x_m);

}  // namespace fb
