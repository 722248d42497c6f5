// Validation tooling for the steel tape, not part of the plant: simulated probes that measure
// the MuJoCo chain against beam theory (plant/tape/beam_theory.h):
// static stiffness under a point load, the first bending frequency, the roller contact and the
// cost of simulating the tape. Used by tests/tape_beam_test.cc, tests/arm_tape_test.cc and the
// convergence study (scripts/tape_convergence.sh).
#pragma once

#include <string>
#include <vector>

#include "plant/tape/beam_theory.h"
#include "plant/tape/tape_params.h"
#include "plant/tape/tape_rest_pose.h"

namespace fb {

// Far-end conditions a probe can test. The model's own supports, plus the two beam-theory
// cases that need a patched model: free (elastic support with k_s = 0) and pinned-pinned (the
// clamped model with both clamp hinges made free).
enum class ProbeSupport { kCantilever, kClampedClamped, kSimplySupported, kClampedSpring };

// Timestep, integrator and the settle (plant/tape/tape_rest_pose.h).
using ProbeOptions = TapeSettleOptions;

struct StaticProbeResult {
  double stiffness_N_per_m = 0.0;  // force / deflection at the load point
  double deflection_m = 0.0;       // downward displacement of the load point
  double settle_s = 0.0;           // simulated time to settle
  double wall_s = 0.0;             // wall-clock time of the simulation
  bool settled = false;
  std::vector<std::string> warnings;  // MuJoCo warnings and divergence counters (must be empty)
};

// Applies force_N downwards at the neutral-axis point at distance a_m from the clamp, with
// gravity off, and lets the damped chain settle. p.support is replaced by `support`;
// kClampedSpring uses p.support_stiffness_N_per_m.
StaticProbeResult ProbeStaticStiffness(const TapeParams& p, ProbeSupport support, double a_m,
                                       double force_N, const ProbeOptions& o = {});

struct FrequencyProbeResult {
  double frequency_Hz = 0.0;  // from upward zero crossings of the tip displacement
  int crossings = 0;
  std::vector<std::string> warnings;
};

// Free vibration of the cantilever (gravity off) released from its static shape under a tip
// load, with damping ratio p.damping_ratio, recorded for record_s.
FrequencyProbeResult ProbeCantileverFrequency(const TapeParams& p, double record_s,
                                              const ProbeOptions& o = {});

struct RollerProbeResult {
  double stiffness_N_per_m = 0.0;      // force / roller displacement (bending and contact)
  double roller_displacement_m = 0.0;  // downward, from first touch
  double tape_deflection_m = 0.0;      // of the tape's neutral axis under the roller
  double penetration_m = 0.0;          // deepest roller-tape contact
  double contact_force_N = 0.0;        // sum of the normal contact forces
  int contacts = 0;
  double settle_s = 0.0, wall_s = 0.0;
  bool settled = false;
  std::vector<std::string> warnings;
};

// A roller of radius_m (0.1 kg, on a damped vertical slide, gravity off) pressed onto the tape
// with force_N at distance a_m from the clamp, support and damping as in p (settle_damping_ratio
// is not used): the contact as the arm sees it.
RollerProbeResult ProbeRollerContact(const TapeParams& p, double a_m, double force_N,
                                     double radius_m, const ProbeOptions& o = {});

// Wall-clock seconds per simulated second of the tape (support as in p, gravity on) with a
// roller pressing 3 N at midspan; −1 if the simulation reported a problem.
double ProbeCostPerSimSecond(const TapeParams& p, double sim_s, const ProbeOptions& o = {});

}  // namespace fb
