// Beam theory for the steel tape and simulated probes that measure the MuJoCo chain against it
// (SPEC §4 validation, §11): static stiffness under a point load, the first bending frequency,
// and the cost of simulating the tape. Used by tests/tape_beam_test.cc and the convergence
// study (scripts/tape_convergence.sh).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "plant/tape/tape_params.h"

namespace fb {

// Euler-Bernoulli stiffness k = P / w(a) of a uniform beam (EI [N·m²], length L [m]) under a
// point load P at distance a from the near end, measured at the load point [N/m].
namespace beam {
// Cantilever (near end clamped, far end free): 3EI / a³ (tip: 3EI/L³). L is unused.
double Cantilever(double EI, double L, double a);
// Both ends clamped: 3 E I L³ / (a³ b³), b = L − a (midspan: 192 EI/L³).
double ClampedClamped(double EI, double L, double a);
// Both ends pinned: 3 E I L / (a² b²) (midspan: 48 EI/L³).
double SimplySupported(double EI, double L, double a);
// Near end clamped, far end on a vertical spring k_s [N/m]. With R the spring's force, tip
// compatibility gives w(a)/P = a³/(3EI) − c² / (1/k_s + L³/(3EI)), c = a²(3L − a)/(6EI).
// k_s → 0 is the cantilever, k_s → ∞ the propped cantilever (midspan: 768EI/(7L³)).
double ClampedSpring(double EI, double L, double a, double k_s);
// First bending frequency of the cantilever, 1.8751² √(EI/(ρA L⁴)) / (2π) [Hz].
double CantileverFrequencyHz(double EI, double rho_A, double L);
}  // namespace beam

// Far-end conditions a probe can test. The model's own supports, plus the two beam-theory
// cases that need a patched model: free (elastic support with k_s = 0) and pinned-pinned (the
// clamped model with both clamp hinges made free).
enum class ProbeSupport { kCantilever, kClampedClamped, kSimplySupported, kClampedSpring };

struct ProbeOptions {
  double timestep_s = 0.0005;
  std::string integrator = "Euler";
  // Damping ratio used while settling (overrides TapeParams::damping_ratio; statics do not
  // depend on damping, settling time does). This heavy damping needs Euler or implicit, which
  // treat joint damping implicitly; RK4 diverges with it.
  double settle_damping_ratio = 0.5;
  double max_settle_s = 20.0;
  // Settled when the deflection changes by less than this fraction over 0.1 s.
  double settle_tolerance = 1e-6;
};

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

// The tape's static shape under gravity (stage at rest, no tool): joint values by name, from a
// heavily damped settle of the tape alone. A host model starts from it instead of the straight
// tape, which would otherwise sag and ring for seconds at the start of a run.
struct TapeRestPose {
  std::vector<std::string> joints;  // tape_hinge<i>, and tape_endcap_* when clamped
  std::vector<double> qpos;         // [rad] or [m], one per joint
  double sag_m = 0.0;               // downward sag at midspan (clamped) or at the tip (elastic)
  bool settled = false;
  std::vector<std::string> warnings;  // MuJoCo warnings while settling (empty when sound)
};
TapeRestPose ComputeTapeRestPose(const TapeParams& p, const ProbeOptions& o = {});
// Writes the pose into d (qpos, zero qvel); throws InputError naming a joint the model lacks.
void ApplyTapeRestPose(const mjModel* m, mjData* d, const TapeRestPose& pose,
                       const std::string& model_name);

}  // namespace fb
