// The sections every scenario has and the scenario layer itself declares: physics, control
// period and task. One declaration per parameter (core/config.h).
#pragma once

#include <algorithm>
#include <string>

#include "core/config.h"

namespace fb {

struct PhysicsParams {
  double timestep_s = 0.0005;
  std::string integrator = "Euler";

  template <class V>
  void Visit(V& v) {
    v(timestep_s, Number("timestep_s", 1e-6, 0.01,
                         "MuJoCo timestep; period_s / timestep_s must be a whole number"));
    v(integrator, Choice("integrator", {"Euler", "RK4", "implicit"}, "MuJoCo integrator"));
  }
};

struct ControlParams {
  double period_s = 0.004;
  double command_delay_s = 0.0;

  template <class V>
  void Visit(V& v) {
    v(period_s, Number("period_s", 1e-4, 1.0, "control period T"));
    v(command_delay_s,
      Number("command_delay_s", 0.0, 1.0,
             "time from the reading at t_k until the servo follows the command computed from "
             "it, a whole number of timesteps below period_s; 0: at once (from the tick's first "
             "physics step). Until then the servo, still at every physics step, tracks the "
             "previous command; with a delay of a step or more the reading at t_k already sees "
             "the servo's torque of the step from t_k"));
  }
};

struct TaskParams {
  double force_N = 30.0;
  std::string force_profile = "step";
  double force_ramp_s = 0.5;
  double initial_gap_m = 0.01;
  double duration_s = 5.0;
  double tracking_start_s = 1.0;
  double path_speed_m_per_s = 0.05;
  double path_start_x_m = 0.0;

  // How far the reference x travels along the path during the tracking stage [m] (signed).
  double PathTravel_m() const {
    return path_speed_m_per_s * std::max(0.0, duration_s - tracking_start_s);
  }
  double PathEnd_x_m() const { return path_start_x_m + PathTravel_m(); }

  template <class V>
  void Visit(V& v) {
    v(force_N, Number("force_N", 1e-3, 1e4, "desired normal force f_d"));
    v(force_profile, Choice("force_profile", {"step", "ramp"},
                            "step: f_d from t = 0; ramp: f_d rises linearly over force_ramp_s"));
    v(force_ramp_s, NonNegative("force_ramp_s", "rise time of the ramp profile"));
    v(initial_gap_m, Number("initial_gap_m", 0.0, 0.5,
                            "distance between roller and surface at t = 0 (approach along z)"));
    v(duration_s, Number("duration_s", 1e-3, 36000.0, "length of the run"));
    v(tracking_start_s,
      NonNegative("tracking_start_s",
                  "when the reference x starts moving along the path (end of contact stage)"));
    v(path_speed_m_per_s,
      Number("path_speed_m_per_s", 0.0, 10.0, "speed of the reference x in tracking"));
    v(path_start_x_m,
      Number("path_start_x_m", -10.0, 10.0, "reference x during the contact stage"));
  }
};

}  // namespace fb
