#include "plant/tape/tape_params.h"

#include <cmath>
#include <stdexcept>

#include "plant/mujoco/model_files.h"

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

const EnumChoice<TapeSupport>& TapeParams::SupportChoice() {
  static const EnumChoice<TapeSupport> kChoice = ChoiceOf<TapeSupport>(
      "support",
      {{"clamped", TapeSupport::kClamped},
       {"elastic", TapeSupport::kElastic},
       {"moving_elastic", TapeSupport::kMovingElastic}},
      "far end: clamped (experiment 1; the jaw lets the tape slide axially, so bending "
      "is pure), on a vertical spring (experiment 2), or on a spring whose base rides "
      "a linear stage (experiment 3)");
  return kChoice;
}

const EnumChoice<StageProfile>& TapeParams::StageProfileChoice() {
  static const EnumChoice<StageProfile> kChoice = ChoiceOf<StageProfile>(
      "stage_profile",
      {{"none", StageProfile::kNone},
       {"sine", StageProfile::kSine},
       {"triangle", StageProfile::kTriangle}},
      "motion of the stage carrying the spring base (moving_elastic): none, sine, or "
      "triangle wave (the paper gives no profile; a slow sine is the default)");
  return kChoice;
}

std::string CheckTape(const TapeParams& p, const SectionContext& cx) {
  std::string err = CheckTimeConstant("contact_timeconst_s", p.contact_timeconst_s, cx.timestep_s);
  if (err.empty()) err = CheckTimeConstant("clamp_timeconst_s", p.clamp_timeconst_s, cx.timestep_s);
  return err;
}

}  // namespace fb
