// The steel tape on its own in MuJoCo, settled: the standalone tape model with a heavily
// damped settle under a point load (TapeSim, SettleTape), and from it the tape's static shape
// under gravity (ComputeTapeRestPose), the state every run on the tape starts from. The
// validation probes (src/validation/tape_probe.h) settle the same way.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "plant/mujoco/mujoco_plant.h"
#include "plant/tape/tape_model.h"
#include "plant/tape/tape_params.h"

namespace fb {

struct TapeSettleOptions {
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

// The tape alone in a standalone model (StandaloneTapeMjcf, named "tape-probe.xml"), with
// every MuJoCo warning of its simulation collected.
struct TapeSim {
  std::unique_ptr<mjModel, MjModelDeleter> m;
  std::unique_ptr<mjData, MjDataDeleter> d;
  std::unique_ptr<TapeBinding> tape;
  std::vector<std::string> warnings;

  // One physics step; false (and a warning) on a MuJoCo error or warning.
  bool Step();
  // Collects the MuJoCo warnings and every warning counter; true when there are none.
  bool Healthy();
  // Sets every tape hinge's damping to beta × its stiffness.
  void SetDampingCoefficient(double beta);
};

// The tape p in a standalone model, gravity on or off, at o's timestep and integrator.
// extra_worldbody is pasted into the world body (e.g. a probe roller) and tool_geoms get
// contact pairs with every segment.
TapeSim MakeTapeSim(const TapeParams& p, bool gravity, const TapeSettleOptions& o,
                    const std::string& extra_worldbody = "",
                    const std::vector<std::string>& tool_geoms = {});

struct SettleResult {
  double deflection_m = 0.0;  // downward displacement of the load point
  double settle_s = 0.0;      // simulated time to settle
  bool settled = false;
};
// Settles s under force_N downwards at the neutral-axis point at rest coordinate a_m from the
// clamp, 0.1 s at a time until the deflection changes by less than o.settle_tolerance.
SettleResult SettleTape(TapeSim& s, double a_m, double force_N, const TapeSettleOptions& o);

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
TapeRestPose ComputeTapeRestPose(const TapeParams& p, const TapeSettleOptions& o = {});
// Writes the pose into d (qpos, zero qvel); throws InputError naming a joint the model lacks.
void ApplyTapeRestPose(const mjModel* m, mjData* d, const TapeRestPose& pose,
                       const std::string& model_name);

}  // namespace fb
