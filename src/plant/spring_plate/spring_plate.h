// The spring-mounted plate of paper §IV, the workpiece of type spring_plate: its parameters,
// the stiffness k_e(t) (eq. 47) and the surface profile under the path (pure functions), and
// the plate as a Workpiece in MuJoCo.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/section.h"
#include "plant/mujoco/workpiece.h"
#include "scenario/scenario.h"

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
  // Its derivative dh/dx at x.
  double SlopeAt(double x_m) const;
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
  double profile_segment_m = 0.002;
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
             "arm: chord length of the capsules the sine plate is built of (chord error "
             "A k² (1 + ρ A k²) s² / 8, k = 2π/λ, ρ = 0.01 m: 6.6 µm at 2 mm for the default "
             "sine)"));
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

// How the profile reaches the roller.
enum class PlateProfile {
  // The plate's top face has the profile's shape along x: for a tool that travels along the
  // path (the arm). Frictionless contact (see SpringPlate).
  kShape,
  // A flat plate, 0.24 m long under the tool at x = 0, whose rest height is the profile at the
  // path coordinate the reference has reached: for a tool that does not travel (the 1-DOF
  // slider of paper §IV). The roller meets one flat box, so the contact keeps friction
  // (condim 3, μ = 0.3).
  kRestHeight,
};

// The paper's §IV environment, the one spring plate of both plants: a rigid plate on a vertical
// spring k_e(t) (eq. 47, written into the model before every step); a fixture carries the
// plate's weight, so that the plate at rest has its top face on the profile, which is 0 at the
// start of the path. The MJCF (body "plate" with the slide "plate_z", geoms plate_seg<i>, a
// mount, pairs with the host's geom "roller") is pasted into the plant's model.
// kShape: the top face is shaped like the profile along x — one box for plane and slope
// (exact); for the sine a row of capsules of radius ρ = 0.01 m along the chords (profile_segment_m)
// of the curve ρ below the profile, whose union's top is the profile within the chord error
// A k² (1 + ρ A k²) s² / 8 (k = 2π/λ; 6.6 µm at 2 mm), massless, on a flat slab that carries
// the plate's mass. A capsule meets the roller (a capsule) in a closed-form test, where a box
// needs the general box-capsule one; the plate spans the path plus plate_overhang_m at both
// ends. The roller-plate contact is frictionless (condim 1): the roller spins freely, so an
// ideal one feels no tangential force. With friction, the roller touching two adjacent chords
// at once cannot roll at both contact points and the friction constraints fight (force spikes
// and single-tick contact losses at every junction of two chords).
// kRestHeight: one flat box; the profile moves the spring's rest position (springref).
class SpringPlate final : public Workpiece {
 public:
  // Reads /workpiece (type spring_plate) and the path extent from /task. floor_z_m is the
  // height of the host's floor, where the plate's mount stands (the picture only).
  SpringPlate(const Scenario& s, PlateProfile how, double floor_z_m);

  const MjcfFragment& Fragment() const override { return fragment_; }
  void Bind(mjModel* m, const std::string& model_name) override;
  void BeforeStep(mjModel* m, mjData* d, double t_s, double x_path_m) const override;
  // k_e(t) and the rest height are passive-force inputs.
  mjtStage ChangedStage() const override { return mjSTAGE_VEL; }
  void SurfaceBand(double x_m, double force_N, double* lo_m, double* hi_m) const override;
  std::string ShapePointer() const override { return "/workpiece/profile"; }
  // plate_z_m (the plate off its rest position), then kShape: surface_z_m (the top face under
  // the roller), kRestHeight: surface_rest_z_m (the rest height, the profile under the path);
  // k_e_N_per_m.
  const std::vector<std::string>& ExtraNames() const override { return extra_names_; }
  void Extras(const mjModel* m, const mjData* d, double x_m, double* out) const override;
  std::string RuntimeNote() const override;

  const SurfaceProfile& profile() const { return profile_; }
  const SpringStiffness& stiffness() const { return stiffness_; }
  PlateProfile how() const { return how_; }

 private:
  SpringPlateParams w_;
  PlateProfile how_;
  SpringStiffness stiffness_;
  SurfaceProfile profile_;
  MjcfFragment fragment_;
  int plate_body_ = -1, plate_jnt_ = -1, plate_qpos_ = -1, plate_dof_ = -1;
  std::vector<std::string> extra_names_;
};

}  // namespace fb
