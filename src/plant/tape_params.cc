#include "plant/tape_params.h"

#include <cmath>
#include <stdexcept>

namespace fb {

double TapeStageMotion::HeightAt(double t_s) const {
  const double tau = t_s - start_s;
  if (tau <= 0.0 || profile == StageProfile::kNone) return 0.0;
  switch (profile) {
    case StageProfile::kNone:
      return 0.0;
    case StageProfile::kSine:
      return amplitude_m * std::sin(2.0 * M_PI * frequency_Hz * tau);
    case StageProfile::kTriangle: {
      // Phase in [0, 1): up from 0 to A over the first quarter, down to −A, back up to 0.
      const double p = frequency_Hz * tau - std::floor(frequency_Hz * tau);
      if (p < 0.25) return 4.0 * amplitude_m * p;
      if (p < 0.75) return amplitude_m * (2.0 - 4.0 * p);
      return amplitude_m * (4.0 * p - 4.0);
    }
  }
  return 0.0;
}

double TapeParams::CantileverOmega1_rad_per_s() const {
  // β₁L = 1.8751 for the first clamped-free mode: ω₁ = (β₁L)² √(EI / (ρA L⁴)).
  constexpr double kBeta1L = 1.87510407;
  return kBeta1L * kBeta1L *
         std::sqrt(BendingStiffness_N_m2() / (MassPerLength_kg_per_m() * std::pow(length_m, 4)));
}

double TapeParams::StiffnessDampingCoefficient_s() const {
  return 2.0 * damping_ratio / CantileverOmega1_rad_per_s();
}

TapeSupport ParseTapeSupport(const std::string& name) {
  if (name == "clamped") return TapeSupport::kClamped;
  if (name == "elastic") return TapeSupport::kElastic;
  if (name == "moving_elastic") return TapeSupport::kMovingElastic;
  throw std::logic_error("unknown tape support " + name);
}

StageProfile ParseStageProfile(const std::string& name) {
  if (name == "none") return StageProfile::kNone;
  if (name == "sine") return StageProfile::kSine;
  if (name == "triangle") return StageProfile::kTriangle;
  throw std::logic_error("unknown stage profile " + name);
}

TapeParams TapeParamsFrom(const ParamValues& v) {
  TapeParams p;
  p.length_m = v.Num("length_m");
  p.width_m = v.Num("width_m");
  p.thickness_m = v.Num("thickness_m");
  p.youngs_modulus_Pa = v.Num("youngs_modulus_Pa");
  p.density_kg_per_m3 = v.Num("density_kg_per_m3");
  p.damping_ratio = v.Num("damping_ratio");
  p.segments = v.Int("segments");
  p.hinge_armature_kg_m2 = v.Num("hinge_armature_kg_m2");
  p.support = ParseTapeSupport(v.Choice("support"));
  p.support_stiffness_N_per_m = v.Num("support_stiffness_N_per_m");
  p.support_damping_N_s_per_m = v.Num("support_damping_N_s_per_m");
  p.support_spring_length_m = v.Num("support_spring_length_m");
  p.stage.profile = ParseStageProfile(v.Choice("stage_profile"));
  p.stage.amplitude_m = v.Num("stage_amplitude_m");
  p.stage.frequency_Hz = v.Num("stage_frequency_Hz");
  p.stage.start_s = v.Num("stage_start_s");
  p.clamp_timeconst_s = v.Num("clamp_timeconst_s");
  p.clamp_x_m = v.Num("clamp_x_m");
  p.top_z_m = v.Num("top_z_m");
  p.contact_timeconst_s = v.Num("contact_timeconst_s");
  p.contact_impedance = v.Num("contact_impedance");
  p.contact_friction = v.Num("contact_friction");
  return p;
}

}  // namespace fb
