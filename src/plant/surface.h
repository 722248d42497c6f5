// The spring-mounted surface of paper §IV: stiffness k_e(t) (eq. 47) and the surface profile
// under the path. Pure functions, no MuJoCo.
#pragma once

#include <cmath>
#include <string>

#include "core/section.h"

namespace fb {

struct SpringStiffness {
  double mean_N_per_m = 0.0;
  double amplitude_N_per_m = 0.0;
  double frequency_rad_per_s = 0.0;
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

// The /workpiece section of type spring_plate, for both plants (the slider's plate and the
// arm's); the arm_ keys only shape the arm's plate.
struct SpringPlateParams {
  double stiffness_N_per_m = 4000.0;
  double stiffness_amplitude_N_per_m = 200.0;
  double stiffness_frequency_rad_per_s = M_PI / 2.0;
  double plate_mass_kg = 0.05;
  double plate_damping_N_s_per_m = 5.0;
  ProfileType profile = ProfileType::kPlane;
  double slope_grade = 0.1;
  double sine_amplitude_m = 0.003;
  double sine_wavelength_m = 0.1;
  double profile_segment_m = 0.001;
  double plate_overhang_m = 0.05;
  double contact_timeconst_s = 0.002;
  double contact_impedance = 0.99;

  // k_e(t) of eq. 47.
  SpringStiffness Stiffness() const {
    return {stiffness_N_per_m, stiffness_amplitude_N_per_m, stiffness_frequency_rad_per_s};
  }
  // The profile under a path that starts at start_x_m.
  SurfaceProfile Profile(double start_x_m) const {
    return {profile, start_x_m, slope_grade, sine_amplitude_m, sine_wavelength_m};
  }
  const std::string& ProfileName() const;

  template <class V>
  void Visit(V& v) {
    v(stiffness_N_per_m, Number("stiffness_N_per_m", 1.0, 1e7, "mean k_e of eq. 47"));
    v(stiffness_amplitude_N_per_m,
      NonNegative("stiffness_amplitude_N_per_m", "amplitude of the k_e variation (eq. 47)"));
    v(stiffness_frequency_rad_per_s,
      NonNegative("stiffness_frequency_rad_per_s",
                  "angular frequency of the k_e variation (eq. 47: π/2)"));
    v(plate_mass_kg,
      Number("plate_mass_kg", 1e-3, 100.0,
             "mass of the plate on its spring (light: the paper's environment is a pure spring)"));
    v(plate_damping_N_s_per_m,
      NonNegative("plate_damping_N_s_per_m", "damping of the plate's mount"));
    v(profile, ProfileChoice());
    v(slope_grade, Number("slope_grade", -1.0, 1.0, "rise of the slope per metre of path"));
    v(sine_amplitude_m, Number("sine_amplitude_m", 0.0, 0.1, "amplitude of the sine profile"));
    v(sine_wavelength_m,
      Number("sine_wavelength_m", 1e-3, 100.0, "wavelength of the sine profile"));
    v(profile_segment_m,
      Number("profile_segment_m", 1e-4, 0.1,
             "arm: length of the flat boxes the sine plate is built of (chord error "
             "A (2π/λ)² s² / 8)"));
    v(plate_overhang_m, Number("plate_overhang_m", 0.0, 1.0,
                               "arm: how far the plate reaches beyond both ends of the path"));
    v(contact_timeconst_s,
      Number("contact_timeconst_s", 1e-5, 1.0,
             "MuJoCo solref time constant of the roller-plate contact; >= 2 timestep_s"));
    v(contact_impedance, Number("contact_impedance", 0.5, 0.9999,
                                "MuJoCo solimp d of the roller-plate contact (stiffer towards 1)"));
  }
  static const EnumChoice<ProfileType>& ProfileChoice();
};

// k_e(t) stays positive; the contact time constant is one MuJoCo does not clamp.
std::string CheckSpringPlate(const SpringPlateParams& p, const SectionContext& cx);

// "<ptr>: <value> is below 2 * timestep_s = <2 dt> (MuJoCo would silently clamp it)" or "".
std::string CheckTimeConstant(const std::string& key, double timeconst_s, double timestep_s);

}  // namespace fb
