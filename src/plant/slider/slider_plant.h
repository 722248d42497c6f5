// The paper's §IV reference plant: a tool of mass m on a vertical slide with viscous and
// Coulomb friction (eq. 48), driven by a PD position servo that believes the mass is m''
// (model mismatch), pressing a roller on a workpiece: the spring plate of paper §IV
// (plant/spring_plate/, k_e(t) of eq. 47). The tool does not travel along x, so for this 1-DOF
// plant the surface profile is the plate's rest height over time (PlateProfile::kRestHeight):
// the profile evaluated at the path coordinate the reference x has reached.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plant/mujoco/mujoco_plant.h"
#include "plant/mujoco/workpiece.h"
#include "scenario/scenario.h"

namespace fb {

// The /plant section of type slider.
struct SliderParams {
  std::string model = "slider.xml";
  double tool_mass_kg = 1.0;
  double estimated_mass_kg = 0.8;
  double viscous_friction_N_s_per_m = 1.0;
  double coulomb_friction_N = 3.0;
  double servo_frequency_Hz = 40.0;
  double servo_damping_ratio = 1.0;

  template <class V>
  void Visit(V& v) {
    v(model, Choice("model", {"slider.xml"}, "MJCF file in models/"));
    v(tool_mass_kg,
      Number("tool_mass_kg", 0.01, 100.0, "mass m of the moving tool (slide, sensor, roller)"));
    v(estimated_mass_kg, Number("estimated_mass_kg", 0.01, 100.0,
                                "mass m'' the servo believes (model mismatch, paper §IV-A)"));
    v(viscous_friction_N_s_per_m, NonNegative("viscous_friction_N_s_per_m", "c_v of eq. 48"));
    v(coulomb_friction_N, NonNegative("coulomb_friction_N", "F_c of eq. 48"));
    v(servo_frequency_Hz, Number("servo_frequency_Hz", 0.1, 1000.0,
                                 "natural frequency of the PD position servo (high gain)"));
    v(servo_damping_ratio, Number("servo_damping_ratio", 0.01, 10.0, "damping ratio of the servo"));
  }
};

// The position servo of the slide, as an industrial drive does it: the 4 ms command is
// interpolated linearly over the next period (fine interpolation, one period of delay) and
// tracked by a PD law with velocity feed-forward and gravity compensation, all computed with
// the mass m'' the servo believes.
struct SliderServo {
  double estimated_mass_kg = 0.0;  // m''
  double omega_rad_per_s = 0.0;    // servo natural frequency
  double zeta = 0.0;
  // Servo force [N] for target (z_t, ż_t) and state (z, ż):
  // m'' (ω²(z_t − z) + 2ζω (ż_t − ż) + g).
  double Force(double z_t, double z_t_dot, double z, double z_dot, double g) const {
    return estimated_mass_kg * (omega_rad_per_s * omega_rad_per_s * (z_t - z) +
                                2.0 * zeta * omega_rad_per_s * (z_t_dot - z_dot) + g);
  }
};

class SliderPlant final : public MujocoPlant {
 public:
  // The height of the floor in models/slider.xml, where a workpiece's mount stands [m].
  static constexpr double kFloorZ_m = -0.12;

  // Loads models/<plant.model>, pastes the workpiece's fragment in at the model's workpiece
  // marker and writes the scenario's parameters.
  SliderPlant(const Scenario& s, std::unique_ptr<Workpiece> workpiece);

  void Reset() override;
  double InitialZ() const override { return initial_z_m_; }
  const std::vector<std::string>& ExtraNames() const override { return extra_names_; }
  const double* Extras() const override { return extras_.data(); }
  std::vector<std::string> EffortNames() const override { return {"servo_force_N"}; }

  const Workpiece& workpiece() const { return *workpiece_; }

 protected:
  void BeginTick(Tick k, double x_c_m, double z_c_m) override;
  void BeforeStep(double t_s, double x_c_m, double z_c_m, double x_path_m) override;
  // The servo sets ctrl only; the workpiece says what it changes.
  mjtStage BeforeStepChanges() const override { return workpiece_->ChangedStage(); }
  void BeforeRead(double t_s) override { workpiece_->BeforeRead(m(), d(), t_s); }
  void AfterForward(double x_path_m) override;

 private:
  std::unique_ptr<Workpiece> workpiece_;
  SliderServo servo_;
  double start_x_m_ = 0.0, initial_z_m_ = 0.0;
  double last_servo_force_N_ = 0.0;
  // Fine interpolation of the command over the current tick: from z_from_ at t_k to z_to_.
  double z_from_ = 0.0, z_to_ = 0.0, tick_t0_ = 0.0;
  int tool_qpos_, tool_dof_, servo_act_;
  std::vector<std::string> extra_names_;
  std::vector<double> extras_;
};

}  // namespace fb
