#include "plant/tape/tape_params.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

double TapeParams::HingeWeight(int node) const {
  const int n = segments;
  if (node < 0 || node > n) throw std::out_of_range("tape hinge node " + std::to_string(node));
  const int from_end = std::min(node, n - node);
  switch (hinge_weights) {
    case HingeWeights::kUniform:
      return from_end == 0 ? 0.5 : 1.0;
    case HingeWeights::kGregory: {
      constexpr double kEnd[4] = {17.0 / 48.0, 59.0 / 48.0, 43.0 / 48.0, 49.0 / 48.0};
      return from_end < 4 ? kEnd[from_end] : 1.0;
    }
    case HingeWeights::kSimpson:
      return from_end == 0 ? 1.0 / 3.0 : (node % 2 == 1 ? 4.0 / 3.0 : 2.0 / 3.0);
  }
  return 1.0;
}

const EnumChoice<HingeWeights>& TapeParams::HingeWeightsChoice() {
  static const EnumChoice<HingeWeights> kChoice = ChoiceOf<HingeWeights>(
      "hinge_weights",
      {{"uniform", HingeWeights::kUniform},
       {"gregory", HingeWeights::kGregory},
       {"simpson", HingeWeights::kSimpson}},
      "how the hinges share the bending compliance, as the weights of a quadrature rule: "
      "uniform (EI/l inside, 2EI/l at the clamps: the trapezoid rule), gregory (the trapezoid "
      "rule with Gregory's end corrections: the same chain with four corrected hinges at each "
      "end, more accurate at the same cost) or simpson (Simpson's rule, N even: exact for "
      "loads at even nodes, so the beam cases hold at a smaller N, where the stiffness varies "
      "more between hinges; see scripts/tape_convergence.sh)");
  return kChoice;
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
  std::string err = CheckTimeConstant(
      "contact_timeconst_s", p.contact_timeconst_s, cx.timestep_s, kMinContactSteps,
      "at 2 timesteps the roller's contact chatters on the light segments: the clamped HI "
      "run's overshoot goes from 0.05 % to 100 % at 1 ms");
  if (err.empty() && p.support == TapeSupport::kClamped)
    err = CheckTimeConstant("clamp_timeconst_s", p.clamp_timeconst_s, cx.timestep_s);
  if (err.empty() && p.hinge_weights == HingeWeights::kGregory && p.segments < 7)
    err = "segments: " + std::to_string(p.segments) +
          " with hinge_weights = gregory; Gregory's four end corrections at each end need at "
          "least 7 segments (or set hinge_weights to uniform)";
  if (err.empty() && p.hinge_weights == HingeWeights::kSimpson && p.segments % 2 != 0)
    err = "segments: " + std::to_string(p.segments) +
          " with hinge_weights = simpson; Simpson's rule pairs the segments, so N must be even";
  return err;
}

}  // namespace fb
