#include "plant/arm/arm_plant.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/text.h"
#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_guard.h"

namespace fb {
namespace {

const char* const kJoints[2] = {"shoulder", "elbow"};
const char* const kActuators[2] = {"shoulder_servo", "elbow_servo"};
// The reach check samples the path and the heights at least this finely [m].
constexpr double kReachStep_m = 1e-3;
constexpr int kMaxReachSamples = 20000;

void SetBodyMass(mjModel* m, int body, double mass_kg) {
  const double scale = mass_kg / m->body_mass[body];
  m->body_mass[body] *= scale;
  for (int i = 0; i < 3; ++i) m->body_inertia[3 * body + i] *= scale;
}

bool IsIdentity(const mjtNum* quat) {
  return quat[0] == 1.0 && quat[1] == 0.0 && quat[2] == 0.0 && quat[3] == 0.0;
}

[[noreturn]] void NotTheArm(const std::string& model, const std::string& why) {
  throw InputError(model + ": not the planar arm forcebench expects: " + why);
}

// The planar geometry, read from the compiled model so that the MJCF is its only source.
ArmGeometry GeometryFrom(const mjModel* m, const std::string& name, const int jnt[2], int link1,
                         int link2, int roller_body, int roller_geom) {
  for (int i = 0; i < 2; ++i) {
    const mjtNum* a = m->jnt_axis + 3 * jnt[i];
    if (m->jnt_type[jnt[i]] != mjJNT_HINGE || a[0] != 0.0 || a[1] != -1.0 || a[2] != 0.0)
      NotTheArm(name, std::string("joint ") + kJoints[i] + " must be a hinge about 0 -1 0");
  }
  if (m->body_parentid[link1] != 0 || m->body_parentid[link2] != link1)
    NotTheArm(name, "link1 must hang on the world and link2 on link1");
  ArmGeometry g;
  g.shoulder = {m->body_pos[3 * link1], m->body_pos[3 * link1 + 2]};
  g.link1_m = m->body_pos[3 * link2];
  if (m->body_pos[3 * link1 + 1] != 0.0 || m->body_pos[3 * link2 + 1] != 0.0 ||
      m->body_pos[3 * link2 + 2] != 0.0 || !IsIdentity(m->body_quat + 4 * link1) ||
      !IsIdentity(m->body_quat + 4 * link2))
    NotTheArm(name, "the links must lie along x in the plane y = 0");
  // The roller axis in link 2's frame: the body offsets from link 2 down to the roller.
  Point2 r;
  for (int b = roller_body; b != link2; b = m->body_parentid[b]) {
    if (b == 0) NotTheArm(name, "the roller must be carried by link2");
    if (!IsIdentity(m->body_quat + 4 * b)) NotTheArm(name, "the tool bodies must not be rotated");
    r.x += m->body_pos[3 * b];
    r.z += m->body_pos[3 * b + 2];
  }
  g.roller = r;
  const mjtNum* gp = m->geom_pos + 3 * roller_geom;
  if (m->geom_type[roller_geom] != mjGEOM_CAPSULE || gp[0] != 0.0 || gp[2] != 0.0)
    NotTheArm(name, "the roller must be a capsule on its body's axis");
  g.roller_radius_m = m->geom_size[3 * roller_geom];
  return g;
}

// The arm's bodies as ArmDynamics sees them, masses and inertias scaled per group: link 1,
// link 2 itself, and the tool (the subtree of tool_root).
std::vector<ArmBody> BodiesFrom(const mjModel* m, int link1, int link2, int tool_root,
                                double scale1, double scale2, double scale_tool) {
  std::vector<ArmBody> out;
  for (int b = 1; b < m->nbody; ++b) {
    ArmBody ab;
    Point2 offset;
    double scale = scale2;
    int p = b;
    for (; p != 0 && p != link1 && p != link2; p = m->body_parentid[p]) {
      if (p == tool_root) scale = scale_tool;
      offset.x += m->body_pos[3 * p];
      offset.z += m->body_pos[3 * p + 2];
    }
    if (p == 0) continue;  // the workpiece
    if (p == link1) {
      ab.link = 1;
      scale = scale1;
    } else {
      ab.link = 2;
    }
    ab.com = {offset.x + m->body_ipos[3 * b], offset.z + m->body_ipos[3 * b + 2]};
    ab.mass_kg = m->body_mass[b] * scale;
    // Inertia about y: row y of the principal frame's rotation, squared, weights the moments.
    mjtNum R[9];
    mju_quat2Mat(R, m->body_iquat + 4 * b);
    for (int k = 0; k < 3; ++k)
      ab.inertia_kg_m2 += R[3 + k] * R[3 + k] * m->body_inertia[3 * b + k];
    ab.inertia_kg_m2 *= scale;
    out.push_back(ab);
  }
  return out;
}

// The representative of a that is nearest to ref, modulo 2π (keeps the targets continuous).
double Unwrap(double a, double ref) {
  return a + 2.0 * M_PI * std::round((ref - a) / (2.0 * M_PI));
}

}  // namespace

ArmPlant::ArmPlant(const Scenario& s, std::unique_ptr<Workpiece> workpiece)
    : MujocoPlant(ModelWithWorkpiece(s.plant.As<ArmParams>().model, *workpiece),
                  s.plant.As<ArmParams>().model, s.period_s(), s.timestep_s(),
                  IntegratorFromName(s.physics.integrator), s.control.command_delay_s),
      workpiece_(std::move(workpiece)) {
  const ArmParams& p = s.plant.As<ArmParams>();
  const std::string& name = model_name();
  mjModel* mm = m();
  int jnt[2];
  for (int i = 0; i < 2; ++i) {
    jnt[i] = RequireId(mm, mjOBJ_JOINT, kJoints[i], name);
    qpos_[i] = mm->jnt_qposadr[jnt[i]];
    dof_[i] = mm->jnt_dofadr[jnt[i]];
    act_[i] = RequireId(mm, mjOBJ_ACTUATOR, kActuators[i], name);
  }
  const int link1 = RequireId(mm, mjOBJ_BODY, "link1", name);
  const int link2 = RequireId(mm, mjOBJ_BODY, "link2", name);
  const int flange = RequireId(mm, mjOBJ_BODY, "flange", name);
  const int sensor = RequireId(mm, mjOBJ_BODY, "sensor", name);
  const int roller = RequireId(mm, mjOBJ_BODY, "roller", name);
  roller_geom_ = RequireId(mm, mjOBJ_GEOM, "roller", name);

  // Masses (true), then the workpiece's own parameters, then the model constants.
  SetBodyMass(mm, link1, p.link1_mass_kg);
  SetBodyMass(mm, link2, p.link2_mass_kg);
  SetSubtreeMass(mm, flange, p.tool_mass_kg);
  workpiece_->Bind(mm, name);
  SetConst(mm, d(), name);

  const ArmGeometry g = GeometryFrom(mm, name, jnt, link1, link2, roller, roller_geom_);
  kin_ = ArmKinematics(g, {p.elbow_margin_rad, p.max_tool_tilt_rad});
  true_dyn_ = ArmDynamics(g, BodiesFrom(mm, link1, link2, flange, 1.0, 1.0, 1.0));
  est_dyn_ = ArmDynamics(
      g, BodiesFrom(mm, link1, link2, flange, p.link1_estimated_mass_kg / p.link1_mass_kg,
                    p.link2_estimated_mass_kg / p.link2_mass_kg,
                    p.tool_estimated_mass_kg / p.tool_mass_kg));

  start_x_m_ = s.task.path_start_x_m;
  double lo = 0.0, surface = 0.0;
  workpiece_->SurfaceBand(start_x_m_, s.task.force_N, &lo, &surface);
  initial_z_m_ = surface + s.task.initial_gap_m;
  CheckReach(s);

  // Servo gains and the joint friction, at the pose that presses on the start of the path.
  const IkSolution nominal = kin_.Solve(start_x_m_, surface);
  double M[2][2], J[2][2];
  est_dyn_.MassMatrix(nominal.q, M);
  kin_.Jacobian(nominal.q, J);
  const double w = 2.0 * M_PI * p.servo_frequency_Hz, zeta = p.servo_damping_ratio;
  const bool full = p.servo_gains == "inertia_matrix";
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const double mij = (full || i == j) ? M[i][j] : 0.0;
      servo_.kp[i][j] = mij * w * w;
      servo_.kd[i][j] = 2.0 * zeta * w * mij;
    }
    const double r = std::hypot(J[0][i], J[1][i]);
    mm->dof_damping[dof_[i]] = p.viscous_friction_N_s_per_m * r * r;
    mm->dof_frictionloss[dof_[i]] = p.coulomb_friction_N * r;
  }

  SetContactGeoms({roller_geom_}, SurfaceGeomIds(mm, workpiece_->Fragment(), name));
  SetForceSensor(RequireId(mm, mjOBJ_SENSOR, "ft_force", name),
                 RequireId(mm, mjOBJ_SITE, "ft_site", name), sensor);
  FinishModel(
      "While a run goes on, the plant writes before every physics step the joint servos' "
      "torques (controls of shoulder_servo and elbow_servo); " +
      workpiece_->RuntimeNote() +
      " At reset it puts the arm in the pose of inverse kinematics for the roller at the start "
      "of the path, the initial gap above the surface.");

  extra_names_ = {"tau_shoulder_N_m", "tau_elbow_N_m", "q_shoulder_rad",
                  "q_elbow_rad",      "tool_tilt_rad", "f_normal_N"};
  const std::vector<std::string>& wx = workpiece_->ExtraNames();
  extra_names_.insert(extra_names_.end(), wx.begin(), wx.end());
  extras_.assign(extra_names_.size(), 0.0);
}

void ArmPlant::CheckReach(const Scenario& s) const {
  const TaskParams& t = s.task;
  const double f = t.force_N, gap = t.initial_gap_m;
  const double margin = s.plant.As<ArmParams>().reach_margin_m;
  const double x0 = start_x_m_;
  const double travel = t.PathTravel_m();
  // At x the roller works between the surface's expected deflection and the approach height,
  // plus the margin; "flat" evaluates the surface at the start of the path instead of at x.
  auto violation = [&](double x, bool flat, double* lo, double* hi) {
    workpiece_->SurfaceBand(flat ? x0 : x, f, lo, hi);
    *lo -= margin;
    *hi += gap + margin;
    return CheckColumn(kin_, x, *lo, *hi, kReachStep_m);
  };
  auto why = [&](const ReachViolation& v, double lo, double hi) {
    return kin_.Explain(v.status, v.x_m, v.z_m) + " (the roller must reach z in [" +
           ShortNumber(lo) + ", " + ShortNumber(hi) +
           "] m there: the surface, its deflection under force_N, initial_gap_m and "
           "reach_margin_m)";
  };
  double lo = 0.0, hi = 0.0;
  if (auto v = violation(x0, true, &lo, &hi))
    throw InputErrorAt(s.source, "/task/path_start_x_m",
                       "the arm cannot press at the start of the path, x = " + ShortNumber(x0) +
                           " m: " + why(*v, lo, hi));
  const int n = std::clamp(static_cast<int>(std::ceil(std::fabs(travel) / kReachStep_m)), 1,
                           kMaxReachSamples);
  for (bool flat : {true, false})
    for (int i = 0; i <= n; ++i) {
      const double x = x0 + travel * i / n;
      if (auto v = violation(x, flat, &lo, &hi)) {
        if (flat)
          throw InputErrorAt(s.source, "/task/path_speed_m_per_s",
                             "the path from x = " + ShortNumber(x0) + " to " +
                                 ShortNumber(x0 + travel) +
                                 " m (path_speed_m_per_s × (duration_s − tracking_start_s)) "
                                 "leaves the arm's workspace at x = " +
                                 ShortNumber(x) + " m: " + why(*v, lo, hi));
        throw InputErrorAt(s.source, workpiece_->ShapePointer(),
                           "the surface under the path takes the roller out of the arm's "
                           "workspace at x = " +
                               ShortNumber(x) + " m: " + why(*v, lo, hi));
      }
    }
}

JointAngles ArmPlant::Joints() const { return {d()->qpos[qpos_[0]], d()->qpos[qpos_[1]]}; }

void ArmPlant::Reset() {
  ResetData(m(), d(), model_name());
  workpiece_->ResetState(m(), d());
  const IkSolution sol = kin_.Solve(start_x_m_, initial_z_m_);
  d()->qpos[qpos_[0]] = sol.q.q1;
  d()->qpos[qpos_[1]] = sol.q.q2;
  q_from_ = q_to_ = q_next_ = sol.q;
  tick_t0_ = 0.0;
  tau_[0] = tau_[1] = 0.0;
  BeforeStep(0.0, start_x_m_, initial_z_m_, start_x_m_);
  std::string err;
  if (!ForwardAndRead(start_x_m_, &err))
    throw InputError(model_name() + ": MuJoCo error in the initial state: " + err);
}

AdvanceResult ArmPlant::Advance(Tick k, double x_c_m, double z_c_m, const PathState& path) {
  const IkSolution sol = kin_.Solve(x_c_m, z_c_m);
  if (sol.status != IkStatus::kOk) {
    AdvanceResult r;
    r.ok = false;
    r.reason = "the command is unreachable: " + kin_.Explain(sol.status, x_c_m, z_c_m);
    return r;
  }
  q_next_ = sol.q;
  return MujocoPlant::Advance(k, x_c_m, z_c_m, path);
}

void ArmPlant::BeginTick(Tick k, double /*x_c_m*/, double /*z_c_m*/) {
  q_from_ = q_to_;
  q_to_ = {Unwrap(q_next_.q1, q_from_.q1), Unwrap(q_next_.q2, q_from_.q2)};
  tick_t0_ = TickTime(k, period_s());
}

void ArmPlant::BeforeStep(double t_s, double /*x_c_m*/, double /*z_c_m*/, double x_path_m) {
  mjModel* mm = m();
  mjData* dd = d();
  workpiece_->BeforeStep(mm, dd, t_s, x_path_m);
  // The joint servos, at the physics rate, on the finely interpolated targets.
  // Beyond 1 while a command delay holds the next command back: the servos go on along this
  // tick's segment.
  const double s = std::max(0.0, (t_s - tick_t0_) / period_s());
  const double from[2] = {q_from_.q1, q_from_.q2}, to[2] = {q_to_.q1, q_to_.q2};
  double e[2], e_dot[2], g_hat[2];
  for (int i = 0; i < 2; ++i) {
    e[i] = from[i] + s * (to[i] - from[i]) - dd->qpos[qpos_[i]];
    e_dot[i] = (to[i] - from[i]) / period_s() - dd->qvel[dof_[i]];
  }
  est_dyn_.GravityTorque(Joints(), -mm->opt.gravity[2], g_hat);
  for (int i = 0; i < 2; ++i) {
    tau_[i] = servo_.kp[i][0] * e[0] + servo_.kp[i][1] * e[1] + servo_.kd[i][0] * e_dot[0] +
              servo_.kd[i][1] * e_dot[1] + g_hat[i];
    dd->ctrl[act_[i]] = tau_[i];
  }
}

void ArmPlant::AfterForward(double /*x_path_m*/) {
  const mjModel* mm = m();
  const mjData* dd = d();
  const mjtNum* rp = dd->geom_xpos + 3 * roller_geom_;
  reading_.x_m = rp[0];
  reading_.z_m = rp[2] - kin_.geometry().roller_radius_m;
  const JointAngles q = Joints();
  extras_[0] = tau_[0];
  extras_[1] = tau_[1];
  extras_[2] = q.q1;
  extras_[3] = q.q2;
  extras_[4] = kin_.Tilt(q);
  extras_[5] = f_normal_N();
  workpiece_->Extras(mm, dd, reading_.x_m, extras_.data() + 6);
}

}  // namespace fb
