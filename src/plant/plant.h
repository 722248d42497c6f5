// The plant: the only layer that talks to MuJoCo. A plant owns its mjModel/mjData, runs the
// position servo at the physics rate, updates the time-varying workpiece and reports forces.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "core/ticks.h"

namespace fb {

// What the plant reports at t_k (after Reset() or Advance()), world frame.
struct PlantReading {
  // The contact force tool -> workpiece along the force-controlled direction −z (pressing down
  // is positive), summed over the tool-workpiece contacts: what the workpiece's vertical support
  // carries and what a z-sensor measures. Where the contact normal is vertical (the slider; the
  // arm on the plane) it is the normal force; on a slope the normal force is larger by
  // 1/cos(slope angle). One implementation: MujocoPlant::ForwardAndRead.
  double f_true_N = 0.0;
  double f_sensor_N = 0.0;  // force sensor along -z, gravity-tared (pressing down is positive)
  double x_m = 0.0;         // tool contact point along the path (slider: the path coordinate)
  double z_m = 0.0;         // tool contact point height (lowest point of the roller)
};

// Where the roller is along the path during a tick: x(t) = x_m + speed * (t - t_k).
struct PathState {
  double x_m = 0.0;
  double speed_m_per_s = 0.0;
};

struct AdvanceResult {
  bool ok = true;
  std::string reason;  // why the run diverged, when !ok
};

class Plant {
 public:
  virtual ~Plant() = default;

  // Initial state at t = 0 with the roller initial_gap_m above the surface; computes forces.
  virtual void Reset() = 0;
  virtual PlantReading Read() const = 0;

  // Advances one control period from t_k = k*T holding the command (x_c, z_c) [m]; path tells
  // where the surface profile is evaluated. On divergence ok is false and the state is left as
  // MuJoCo left it.
  virtual AdvanceResult Advance(Tick k, double x_c_m, double z_c_m, const PathState& path) = 0;

  // The reference height z_d at which the command starts (the roller's initial height) [m].
  virtual double InitialZ() const = 0;

  // Extra per-tick columns (names carry units) and their current values.
  virtual const std::vector<std::string>& ExtraNames() const = 0;
  virtual const double* Extras() const = 0;
  // Names among ExtraNames() that are actuator efforts, for the peak-effort metric.
  virtual std::vector<std::string> EffortNames() const = 0;

  // The MJCF as simulated (every run-time parameter written back).
  virtual std::string ModelXml() const = 0;

  // The model file's name, for messages.
  virtual const std::string& ModelName() const = 0;
  virtual const mjModel* model() const = 0;
  virtual const mjData* data() const = 0;
};

}  // namespace fb
