// Parameters of the deformable steel-tape workpiece (paper §V, docs/concepts/plants.md): geometry
// and material of the strip, its discretisation into hinged rigid segments, the far-end support and
// the linear stage that can carry it, and the roller-tape contact. SI units throughout.
//
// Frames (world): the tape lies along +x from its clamped (near) end at x = clamp_x_m, its
// width along y centred on y = 0, its thickness along z; at rest (straight, before gravity sag)
// the top surface is at z = top_z_m. The far end is at x = clamp_x_m + length_m.
//
// The parameters are declared once, in TapeParams::Visit; the struct depends on core only.
#pragma once

#include <string>

#include "core/section.h"

namespace fb {

enum class TapeSupport { kClamped, kElastic, kMovingElastic };
enum class StageProfile { kNone, kSine, kTriangle };
// How the chain's hinges share the bending compliance (see TapeParams::HingeWeight).
enum class HingeWeights { kUniform, kGregory, kSimpson };

// The linear stage that carries the far-end spring's base (support = moving_elastic).
struct TapeStageMotion {
  StageProfile profile = StageProfile::kSine;
  double amplitude_m = 0.005;  // peak displacement of the stage from its rest height
  double frequency_Hz = 0.1;   // cycles per second of the periodic motion
  double start_s = 0.0;        // the stage rests until this time, then starts at phase 0
  // Height of the stage above its rest position at time t [m]; 0 before start_s. Sine:
  // A sin(2π f τ); triangle: a triangle wave of peak A rising from 0 at τ = 0 (τ = t − start_s).
  double HeightAt(double t_s) const;
};

// Upper bound on segments: Debian's tinyxml2 refuses XML nested deeper than about 96 elements,
// and the chain is one nested body per segment.
constexpr int kMaxTapeSegments = 80;
// The roller-tape contact's solref time constant must span this many physics steps.
constexpr int kMinContactSteps = 3;

struct TapeParams {
  // The strip (paper §V: 500 × 20 × 1 mm steel).
  double length_m = 0.5;
  double width_m = 0.02;
  double thickness_m = 0.001;
  double youngs_modulus_Pa = 200e9;
  double density_kg_per_m3 = 7850.0;
  // Structural damping as the damping ratio of the first clamped-free bending mode. Every hinge
  // gets damping c = β k (stiffness-proportional, β = 2 ζ / ω₁ of the analytic cantilever).
  double damping_ratio = 0.02;

  // Discretisation: N rigid box segments of length ℓ = L/N, a hinge about y at each of the N + 1
  // nodes x_i = iℓ (the two clamp hinges included) with stiffness EI / (w_i ℓ), each with a
  // small armature that keeps a stiff roller contact on the light segments from chattering at
  // 0.25-1 ms steps. The weights w_i are those of a quadrature rule: a chain's deflection at
  // x is Σ w_i ℓ (x − x_i)₊ κ(x_i), the rule applied to ∫ (x − s)₊ κ(s) ds (HingeWeight).
  int segments = 40;
  HingeWeights hinge_weights = HingeWeights::kGregory;
  double hinge_armature_kg_m2 = 1e-4;

  // The far end.
  TapeSupport support = TapeSupport::kClamped;
  double support_stiffness_N_per_m = 300.0;  // the vertical spring (elastic supports)
  double support_damping_N_s_per_m = 0.5;    // its viscous damping
  double support_spring_length_m = 0.1;      // its rest length; its base sits this far below
  TapeStageMotion stage;                     // moving_elastic only
  double clamp_timeconst_s = 0.002;          // far clamp equalities' solref (clamped)

  // Placement (world frame, see the file comment).
  double clamp_x_m = -0.25;
  double top_z_m = 0.0;

  // Roller-tape contact.
  double contact_timeconst_s = 0.003;
  double contact_impedance = 0.99;
  double contact_friction = 0.3;

  // Derived quantities.
  double SecondMomentOfArea_m4() const {
    return width_m * thickness_m * thickness_m * thickness_m / 12.0;
  }
  double BendingStiffness_N_m2() const { return youngs_modulus_Pa * SecondMomentOfArea_m4(); }
  double MassPerLength_kg_per_m() const { return density_kg_per_m3 * width_m * thickness_m; }
  double SegmentLength_m() const { return length_m / segments; }
  // Quadrature weight w_i of node i in [0, N] (in units of ℓ; they sum to N):
  //   uniform: the trapezoid rule (Hencky's bar chain): 1/2 at the clamps, 1 inside;
  //   gregory: the trapezoid rule with Gregory's end corrections, exact for cubics: 17/48,
  //            59/48, 43/48, 49/48 from each end, 1 inside (N >= 7);
  //   simpson: Simpson's rule, 1/3, 4/3, 2/3, 4/3, …, 1/3 (N even): a load at an even node is
  //            exact, but a load between nodes errs more than with uniform inner weights.
  double HingeWeight(int node) const;
  // Stiffness EI / (w_i ℓ) of the hinge at node i [N·m/rad].
  double HingeStiffness_N_m_per_rad(int node) const {
    return BendingStiffness_N_m2() / (HingeWeight(node) * SegmentLength_m());
  }
  // First bending angular frequency of the clamped-free strip (Euler-Bernoulli) [rad/s].
  double CantileverOmega1_rad_per_s() const;
  // β of the stiffness-proportional damping [s]: hinge damping = β × hinge stiffness.
  double StiffnessDampingCoefficient_s() const;

  template <class V>
  void Visit(V& v) {
    v(length_m, Number("length_m", 0.01, 10.0,
                       "free length L of the strip between the clamped end and the far end"));
    v(width_m, Number("width_m", 1e-4, 1.0, "width b of the strip (along y)"));
    v(thickness_m,
      Number("thickness_m", 1e-5, 0.1, "thickness h of the strip (along z); I = b h^3 / 12"));
    v(youngs_modulus_Pa, Number("youngs_modulus_Pa", 1e6, 1e13,
                                "Young's modulus E of the strip material (steel 200e9)"));
    v(density_kg_per_m3,
      Number("density_kg_per_m3", 1.0, 1e5, "density rho of the strip material (steel 7850)"));
    v(damping_ratio,
      Number("damping_ratio", 0.0, 0.2,
             "structural damping: damping ratio of the first clamped-free bending mode; hinge "
             "damping = (2 zeta / omega_1) x hinge stiffness (stiffness-proportional). Above "
             "0.2 a stiff roller contact chatters at 1 ms steps; RK4 (explicit damping) needs "
             "<= 0.02 at N = 80 and 1 ms"));
    v(segments,
      Integer("segments", 4, kMaxTapeSegments,
              "number N of rigid segments of the hinged chain (>= 7 with gregory hinge "
              "weights, even with simpson); the stiffness error against beam theory falls as "
              "1/N^2 (scripts/tape_convergence.sh prints it against N)"));
    v(hinge_weights, HingeWeightsChoice());
    v(hinge_armature_kg_m2,
      NonNegative("hinge_armature_kg_m2",
                  "rotor inertia added to every hinge, a numerical regulariser: without it "
                  "the light segments chatter under the roller. 1e-4 keeps the contact clean "
                  "for N <= 80 at 0.25-1 ms steps and lowers the higher bending frequencies "
                  "(scripts/tape_convergence.sh prints by how much); 2e-5 suffices when "
                  "contact_timeconst_s >= 4 timestep_s"));
    v(support, SupportChoice());
    v(support_stiffness_N_per_m,
      Number("support_stiffness_N_per_m", 0.0, 1e7,
             "stiffness k_s of the far-end vertical spring (elastic supports; 0 leaves the far "
             "end free, a cantilever). The paper gives no value; 300 N/m is comparable to the "
             "clamped tape's 512 N/m"));
    v(support_damping_N_s_per_m,
      NonNegative("support_damping_N_s_per_m",
                  "viscous damping of the far-end spring (elastic supports)"));
    v(support_spring_length_m,
      Number("support_spring_length_m", 0.01, 10.0,
             "rest length of the far-end spring; its base sits this far below the tape's "
             "neutral axis"));
    v(stage.profile, StageProfileChoice());
    v(stage.amplitude_m, Number("stage_amplitude_m", 0.0, 0.1,
                                "peak vertical displacement of the stage from its rest height"));
    v(stage.frequency_Hz,
      Number("stage_frequency_Hz", 0.0, 100.0, "frequency of the stage motion"));
    v(stage.start_s,
      NonNegative("stage_start_s", "time at which the stage starts moving (at phase 0, rising)"));
    v(clamp_timeconst_s,
      Number("clamp_timeconst_s", 1e-5, 1.0,
             "MuJoCo solref time constant of the far clamp's two equalities (support = "
             "clamped; unused otherwise); >= 2 timestep_s. They hold the light tape end, so a "
             "slower one softens the clamp"));
    v(clamp_x_m, Number("clamp_x_m", -10.0, 10.0,
                        "world x of the clamped (near) end; the tape extends along +x"));
    v(top_z_m, Number("top_z_m", -10.0, 10.0,
                      "world z of the tape's top surface at rest (straight, before gravity sag)"));
    v(contact_timeconst_s,
      Number("contact_timeconst_s", 1e-5, 1.0,
             "MuJoCo solref time constant of the roller-tape contacts; >= 3 timestep_s (at 2 "
             "the roller chatters on the light segments)"));
    v(contact_impedance, Number("contact_impedance", 0.5, 0.9999,
                                "MuJoCo solimp d of the roller-tape contacts (stiffer towards 1)"));
    v(contact_friction,
      NonNegative("contact_friction", "sliding friction coefficient of the roller on the tape"));
  }
  static const EnumChoice<TapeSupport>& SupportChoice();
  static const EnumChoice<StageProfile>& StageProfileChoice();
  static const EnumChoice<HingeWeights>& HingeWeightsChoice();
};

// The tape's time constants span enough steps (the contact's kMinContactSteps, the far clamp's
// the 2 below which MuJoCo clamps it), and N suits the hinge weights (gregory: N >= 7,
// simpson: N even).
std::string CheckTape(const TapeParams& p, const SectionContext& cx);

}  // namespace fb
