// The deformable steel tape as MJCF (paper §V): a chain of N rigid box segments joined
// by hinges about y, one end clamped, the far end clamped, on a vertical spring, or on a spring
// whose base rides a linear stage. BuildTapeFragment() returns the pieces another model (the
// 2-DOF arm) merges into its own sections; StandaloneTapeMjcf() wraps them into a complete
// model for tests and probes. TapeBinding finds the tape in a loaded model and moves the stage.
//
// Modelling (validated against beam theory in tests/tape_beam_test.cc):
// - segment i (body tape_seg<i>, geom tape_seg<i>) spans x ∈ [x0 + iℓ, x0 + (i+1)ℓ], ℓ = L/N;
//   hinge tape_hinge<i> sits at its near end, node i. A hinge lumps the bending of the beam
//   around its node: its stiffness EI / (w_i ℓ) takes w_i from a quadrature rule over the nodes
//   (TapeParams::HingeWeight: uniform is the Hencky bar chain, EI/ℓ inside and 2EI/ℓ at the
//   clamps, which lump half a segment; corrected reaches its accuracy with fewer segments).
// - clamped far end: a light end cap (body tape_endcap, the tape inside the far jaw) hangs on
//   the last segment by the far clamp's hinge (node N). Two tendon equalities hold it: the
//   fixed tendon tape_far_clamp_angle (the sum of all hinge angles, the cap's orientation) at
//   0, and the spatial tendon tape_far_clamp_height from the tape end to an anchor 1 m below
//   at its length, which fixes the end's height and leaves it free to slide along the tape
//   (an inextensible chain between two axially fixed points cannot deflect, so a fully fixed
//   clamp would measure the constraint's softness, not bending). Two constraint rows and one
//   degree of freedom, where a welded cap on a slide would cost six rows and two.
// - elastic far end: a spatial tendon (tape_support_spring) from the tip site tape_tip down to
//   the site tape_spring_base on the mocap body tape_stage, with the spring's stiffness and
//   damping. Its rest length equals the initial distance, so the straight tape is unloaded.
//   moving_elastic: the plant moves tape_stage each physics step (TapeBinding::BeforeStep).
// - damping: hinge damping = β × hinge stiffness (stiffness-proportional, Rayleigh β), so the
//   modal damping ratio grows with modal frequency, ζ_n = β ω_n / 2, as structural damping
//   does, and the ratio of the first mode does not depend on N. MuJoCo's Euler and implicit
//   integrators treat joint damping implicitly, so the free tape is stable for any β; but the
//   constraint solver does not see that implicit damping, so under a stiff roller contact
//   heavy damping (ζ > 0.2 at 1 ms) chatters. RK4 integrates damping explicitly.
// - the hinge armature is a numerical regulariser (see TapeParams' hinge_armature_kg_m2).
// - tape geoms collide with nothing by default (contype = conaffinity = 0): contact with the
//   tool comes only from explicit <pair>s, with stiff solref/solimp (MuJoCo's default contact
//   lets a roller sink millimetres into the light segments).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "plant/mujoco/workpiece.h"
#include "plant/tape/tape_params.h"

namespace fb {

// The tape's MJCF. For every geom name in tool_geoms and every segment a contact <pair> is
// emitted, so the host's roller geom name must be given here. Requires 1 <= segments <=
// kMaxTapeSegments (throws std::invalid_argument otherwise; TapeParams::Visit bounds it).
MjcfFragment BuildTapeFragment(const TapeParams& p, const std::vector<std::string>& tool_geoms);

struct StandaloneOptions {
  double timestep_s = 0.0005;
  std::string integrator = "Euler";  // "Euler" | "RK4" | "implicit"
  bool gravity = true;               // −9.81 m/s² along z, or none
  std::string extra_worldbody;       // e.g. a probe body pressing on the tape
};

// A complete <mujoco> model holding only the fragment (and the extras): for tests and probes.
std::string StandaloneTapeMjcf(const MjcfFragment& f, const StandaloneOptions& o = {});

// The tape inside a loaded model: element ids, the stage motion, the surface shape.
class TapeBinding {
 public:
  // Finds the elements BuildTapeFragment(p, …) made; throws InputError naming a missing one.
  TapeBinding(const mjModel* m, const TapeParams& p, const std::string& model_name);

  // Moves the stage (moving_elastic) to its height at t [s]; call before every physics step.
  // The other supports leave d untouched.
  void BeforeStep(mjData* d, double t_s) const;

  // World z of the tape's top surface above world x, from the segment poses in d (valid after
  // mj_kinematics / mj_forward). Outside the tape, the height at the nearer end.
  double TopSurfaceZ(const mjData* d, double x_m) const;
  // World position of the neutral-axis point that lay at x (at rest) on the tape [m].
  void MaterialPoint(const mjData* d, double x_rest_m, mjtNum out[3]) const;
  // The body of the segment holding the rest coordinate x, and x's offset along it [m].
  int SegmentBody(double x_rest_m, double* offset_m) const;

  const std::vector<int>& surface_geoms() const { return geoms_; }
  const std::vector<int>& hinge_joints() const { return hinges_; }
  int stage_mocap() const { return stage_mocap_; }  // mocap index, −1 when none
  double StageZ(double t_s) const { return stage_rest_z_m_ + params_.stage.HeightAt(t_s); }
  const TapeParams& params() const { return params_; }

 private:
  TapeParams params_;
  std::vector<int> bodies_, geoms_, hinges_;
  int stage_mocap_ = -1;
  double stage_rest_z_m_ = 0.0;
};

}  // namespace fb
