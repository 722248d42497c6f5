// The 2-DOF planar arm (models/arm.xml, docs/concepts/plants.md) pressing its roller on a workpiece
// (a Workpiece: the spring plate of plant/spring_plate/, the steel tape of plant/tape/).
//
// Position-controlled like an industrial robot: every tick the command (x_c, z_c) — the
// roller's lowest point — goes through analytic inverse kinematics (elbow up); the joint
// targets are interpolated linearly over the next period (fine interpolation, as the slider
// does) and tracked by one PD loop per joint at the physics rate, with velocity feed-forward and
// gravity compensation, both computed with the estimated link masses (model mismatch). The
// gains come from the estimated inertia M'' at the pose that presses on the start of the path:
// servo_gains "per_joint" (default, decentralised joint servos as on an industrial drive):
// K_p,ii = M''_ii ω², K_d,ii = 2 ζ ω M''_ii; the inertia coupling then splits the response (with
// the default masses the tool's z motion rides a 29 Hz mode with damping ratio 0.72, where the
// slider's servo has 36 Hz and 0.89); "inertia_matrix": K_p = ω² M'', K_d = 2 ζ ω M'', the
// slider's servo in every direction at that pose.
//
// Friction (paper eq. 48 is stated at the tool): joint i gets the friction that the tool-level
// friction would put on it if that joint alone moved the tool, c_v,i = c_v r_i² [N·m·s/rad] and
// F_c,i = F_c r_i [N·m], r_i = distance from joint i's axis to the roller's contact point at the
// start of the path. MuJoCo's dof_damping and dof_frictionloss carry them (see model.xml). With
// the default pose this is 3.3 N and 0.77 N·s/m for motion along z, 6.0 N and 2.1 N·s/m along x.
//
// Forces: f_true_N is the contact force's component along the force-controlled direction −z
// (what the plate's vertical spring carries and what the z-sensor measures; on the plane it is
// the normal force). The normal force's magnitude is the extra column f_normal_N; on a slope
// the two differ by the factor cos(slope angle).
//
// Reach: the constructor checks that the whole path (start x, path speed × tracking time, the
// surface heights under it, the expected deflection under f_d, ± reach_margin_m) is reachable
// on the elbow-up branch within the elbow margin and the tilt limit, and throws InputError
// naming /task/path_start_x_m, /task/path_speed_m_per_s or the workpiece's shape parameter. A
// command that leaves the workspace during a run ends it (Advance returns ok = false).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plant/arm/arm_kinematics.h"
#include "plant/mujoco/mujoco_plant.h"
#include "plant/mujoco/workpiece.h"
#include "scenario/scenario.h"

namespace fb {

// The /plant section of type arm.
struct ArmParams {
  std::string model = "arm.xml";
  double link1_mass_kg = 3.0;
  double link2_mass_kg = 2.0;
  double tool_mass_kg = 1.0;
  double link1_estimated_mass_kg = 2.4;
  double link2_estimated_mass_kg = 1.6;
  double tool_estimated_mass_kg = 0.8;
  double viscous_friction_N_s_per_m = 1.0;
  double coulomb_friction_N = 3.0;
  double servo_frequency_Hz = 40.0;
  double servo_damping_ratio = 1.0;
  std::string servo_gains = "per_joint";
  double elbow_margin_rad = 0.2;
  double max_tool_tilt_rad = 0.35;
  double reach_margin_m = 0.05;

  template <class V>
  void Visit(V& v) {
    v(model, Choice("model", {"arm.xml"},
                    "MJCF file in models/ (the arm; the workpiece is pasted in at load)"));
    v(link1_mass_kg, Number("link1_mass_kg", 0.01, 100.0, "mass of link 1 with its motor"));
    v(link2_mass_kg, Number("link2_mass_kg", 0.01, 100.0, "mass of link 2 with its motor"));
    v(tool_mass_kg, Number("tool_mass_kg", 0.01, 100.0,
                           "mass of the tool: flange, sensor and roller (as the slider's tool)"));
    v(link1_estimated_mass_kg,
      Number("link1_estimated_mass_kg", 0.01, 100.0,
             "link 1 mass the servo's gains and gravity compensation believe"));
    v(link2_estimated_mass_kg,
      Number("link2_estimated_mass_kg", 0.01, 100.0,
             "link 2 mass the servo believes (model mismatch, paper §IV-A)"));
    v(tool_estimated_mass_kg, Number("tool_estimated_mass_kg", 0.01, 100.0,
                                     "tool mass the servo believes (the slider's m'' = 0.8 m)"));
    v(viscous_friction_N_s_per_m,
      NonNegative("viscous_friction_N_s_per_m",
                  "c_v of eq. 48 at the tool; joint i gets c_v r_i^2, r_i its "
                  "distance to the contact point at the start of the path"));
    v(coulomb_friction_N,
      NonNegative("coulomb_friction_N", "F_c of eq. 48 at the tool; joint i gets F_c r_i [N m]"));
    v(servo_frequency_Hz,
      Number("servo_frequency_Hz", 0.1, 1000.0,
             "natural frequency of each joint's PD servo on its estimated inertia"));
    v(servo_damping_ratio,
      Number("servo_damping_ratio", 0.01, 10.0, "damping ratio of the servos"));
    v(servo_gains, Choice("servo_gains", {"per_joint", "inertia_matrix"},
                          "per_joint: K_ii = M''_ii ω² (decentralised drives); inertia_matrix: "
                          "K = ω² M'' (the slider's servo in every direction)"));
    v(elbow_margin_rad,
      Number("elbow_margin_rad", 0.0, 1.5,
             "least angle between the elbow and its stretched or folded singularity"));
    v(max_tool_tilt_rad,
      Number("max_tool_tilt_rad", 0.0, 1.5,
             "largest tilt of the tool from the vertical (it follows the links)"));
    v(reach_margin_m,
      NonNegative("reach_margin_m",
                  "band above and below the expected command heights that must be "
                  "reachable along the whole path (checked when the plant is built)"));
  }
};

// The joint-space PD gains; index 0 shoulder, 1 elbow (diagonal for per-joint servos).
struct ArmServo {
  double kp[2][2] = {{0.0, 0.0}, {0.0, 0.0}};  // [N·m/rad]
  double kd[2][2] = {{0.0, 0.0}, {0.0, 0.0}};  // [N·m·s/rad]
};

class ArmPlant final : public MujocoPlant {
 public:
  // The height of the floor in models/arm.xml, where a workpiece's mount stands [m].
  static constexpr double kFloorZ_m = -0.4;

  // Loads models/<plant.model>, pastes the workpiece's fragment in and writes the scenario's
  // parameters. Throws InputError for an unreachable path or a model that is not the arm.
  ArmPlant(const Scenario& s, std::unique_ptr<Workpiece> workpiece);

  void Reset() override;
  AdvanceResult Advance(Tick k, double x_c_m, double z_c_m, const PathState& path) override;
  double InitialZ() const override { return initial_z_m_; }
  const std::vector<std::string>& ExtraNames() const override { return extra_names_; }
  const double* Extras() const override { return extras_.data(); }
  std::vector<std::string> EffortNames() const override {
    return {"tau_shoulder_N_m", "tau_elbow_N_m"};
  }

  const ArmKinematics& kinematics() const { return kin_; }
  const ArmDynamics& true_dynamics() const { return true_dyn_; }
  const ArmServo& servo() const { return servo_; }
  const Workpiece& workpiece() const { return *workpiece_; }
  JointAngles Joints() const;
  // qpos/qvel addresses of the shoulder and elbow (for tests).
  int qpos_adr(int joint) const { return qpos_[joint]; }
  int dof_adr(int joint) const { return dof_[joint]; }

 protected:
  void BeginTick(Tick k, double x_c_m, double z_c_m) override;
  void BeforeStep(double t_s, double x_c_m, double z_c_m, double x_path_m) override;
  // The servo sets ctrl only; the workpiece says what it changes.
  mjtStage BeforeStepChanges() const override { return workpiece_->ChangedStage(); }
  void BeforeRead(double t_s) override { workpiece_->BeforeRead(m(), d(), t_s); }
  void AfterForward(double x_path_m) override;

 private:
  void CheckReach(const Scenario& s) const;

  std::unique_ptr<Workpiece> workpiece_;
  ArmKinematics kin_;
  ArmDynamics true_dyn_, est_dyn_;
  ArmServo servo_;
  double start_x_m_ = 0.0, initial_z_m_ = 0.0;
  int qpos_[2], dof_[2], act_[2];
  int roller_geom_ = -1;
  // Fine interpolation: joint targets move from q_from_ at t_k to q_to_ over the tick.
  JointAngles q_from_, q_to_, q_next_;
  double tick_t0_ = 0.0;
  double tau_[2] = {0.0, 0.0};
  std::vector<std::string> extra_names_;
  std::vector<double> extras_;
};

}  // namespace fb
