#include "plant/mujoco/mujoco_plant.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"
#include "core/ticks.h"
#include "plant/mujoco/mjcf_writeback.h"
#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_guard.h"

namespace fb {
namespace {

// text as an XML comment indented by two, wrapped at 100 columns.
std::string Comment(const std::string& text) {
  std::string out = "  <!--", word;
  std::size_t line = out.size();
  std::istringstream words(text);
  while (words >> word) {
    if (line + 1 + word.size() > 100) {
      out += "\n      ";
      line = 6;
    } else {
      out += ' ';
      ++line;
    }
    out += word;
    line += word.size();
  }
  return out + " -->";
}

std::string WithHeader(const std::string& xml, const std::string& header) {
  MjcfText x(xml);
  x.InsertAfterRoot(header);
  return x.str();
}

// |qvel| beyond this means the state has left any physical meaning for a benchmark plant.
constexpr double kMaxSpeed = 100.0;  // [m/s or rad/s]

}  // namespace

StepInputs::StepInputs(const mjModel* m, bool with_model)
    : nu(m->nu),
      nv(m->nv),
      nmocap3(3 * m->nmocap),
      njnt(with_model ? m->njnt : 0),
      nq(with_model ? m->nq : 0) {}

void StepInputs::Append(const mjModel* m, const mjData* d, std::vector<mjtNum>* out) const {
  out->insert(out->end(), d->ctrl, d->ctrl + nu);
  out->insert(out->end(), d->qfrc_applied, d->qfrc_applied + nv);
  out->insert(out->end(), d->mocap_pos, d->mocap_pos + nmocap3);
  out->insert(out->end(), d->qacc_warmstart, d->qacc_warmstart + nv);
  out->insert(out->end(), m->jnt_stiffness, m->jnt_stiffness + njnt);
  out->insert(out->end(), m->qpos_spring, m->qpos_spring + nq);
}

void StepInputs::Apply(const mjtNum* r, mjModel* m, mjData* d) const {
  mju_copy(d->ctrl, r, nu);
  mju_copy(d->qfrc_applied, r += nu, nv);
  mju_copy(d->mocap_pos, r += nv, nmocap3);
  mju_copy(d->qacc_warmstart, r += nmocap3, nv);
  mju_copy(m->jnt_stiffness, r += nv, njnt);
  mju_copy(m->qpos_spring, r += njnt, nq);
}

int RequireId(const mjModel* m, mjtObj type, const char* name, const std::string& model_name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0)
    throw InputError(model_name + ": the model has no " + mju_type2Str(type) + " named \"" + name +
                     "\"");
  return id;
}

void SetSubtreeMass(mjModel* m, int body, double mass_kg) {
  auto in_subtree = [&](int b) {
    for (int p = b; p > 0; p = m->body_parentid[p])
      if (p == body) return true;
    return false;
  };
  double total = 0.0;
  for (int b = 0; b < m->nbody; ++b)
    if (in_subtree(b)) total += m->body_mass[b];
  const double scale = mass_kg / total;
  for (int b = 0; b < m->nbody; ++b)
    if (in_subtree(b)) {
      m->body_mass[b] *= scale;
      for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] *= scale;
    }
}

MujocoPlant::MujocoPlant(std::string mjcf, std::string model_name, double period_s,
                         double timestep_s, int integrator, double command_delay_s)
    : model_name_(std::move(model_name)), model_xml_(std::move(mjcf)), period_s_(period_s) {
  m_.reset(LoadModelFromString(model_xml_, model_name_, ModelsDir() + "/" + model_name_));
  mjModel* m = m_.get();
  mjModel* base = nullptr;
  CallMujoco(model_name_ + ": mj_copyModel", [m, &base] { base = mj_copyModel(nullptr, m); });
  base_.reset(base);
  m->opt.timestep = timestep_s;
  m->opt.integrator = integrator;
  n_sub_ = static_cast<int>(ExactRatio(period_s, m->opt.timestep));
  if (n_sub_ <= 0)
    throw InputError(model_name_ + ": the control period is not a whole number of timesteps");
  delay_steps_ =
      command_delay_s > 0 ? static_cast<int>(ExactRatio(command_delay_s, timestep_s)) : 0;
  if (command_delay_s > 0 && (delay_steps_ <= 0 || delay_steps_ >= n_sub_))
    throw InputError(model_name_ +
                     ": the command delay is not a whole number of timesteps below "
                     "the control period");
  d_.reset(MakeData(m, model_name_));
}

MujocoPlant::~MujocoPlant() = default;

void MujocoPlant::SetContactGeoms(const std::vector<int>& tool_geoms,
                                  const std::vector<int>& workpiece_geoms) {
  is_tool_geom_.assign(m_->ngeom, 0);
  is_workpiece_geom_.assign(m_->ngeom, 0);
  for (int g : tool_geoms) is_tool_geom_[g] = 1;
  for (int g : workpiece_geoms) is_workpiece_geom_[g] = 1;
}

void MujocoPlant::SetForceSensor(int sensor_id, int site_id, int sensed_body_id) {
  sensor_adr_ = m_->sensor_adr[sensor_id];
  site_id_ = site_id;
  sensed_body_ = sensed_body_id;
}

void MujocoPlant::FinishModel(const std::string& runtime_note) {
  if (!base_) throw std::logic_error(model_name_ + ": FinishModel called twice");
  const std::string text = WriteBackMjcf(model_xml_, base_.get(), m_.get());
  const std::string header = Comment("The model as simulated: " + model_name_ +
                                     " with the scenario's values written in at full "
                                     "precision. " +
                                     runtime_note);
  const std::string xml = WithHeader(text, header);
  std::unique_ptr<mjModel, MjModelDeleter> done(LoadModelFromString(xml, model_name_));
  const std::string diff = FirstModelDifference(m_.get(), done.get());
  if (!diff.empty())
    throw std::logic_error(model_name_ +
                           ": the MJCF written back does not reproduce the model: " + diff);
  model_xml_ = xml;
  m_ = std::move(done);
  d_.reset(MakeData(m_.get(), model_name_));
  forward_current_ = false;
  base_.reset();
}

void MujocoPlant::ReplaceModel(mjModel* m) {
  std::unique_ptr<mjModel, MjModelDeleter> owned(m);
  const std::string diff = FirstModelDifference(m_.get(), m);
  if (diff.rfind("size ", 0) == 0)
    throw InputError(model_name_ + ": the replacement model differs in " + diff.substr(5));
  mjData* d = MakeData(m, model_name_);
  m_ = std::move(owned);
  d_.reset(d);
  forward_current_ = false;
}

bool MujocoPlant::ForwardAndRead(double x_path_m, std::string* reason) {
  if (delay_steps_ > 0) warm_start_found_.assign(d_->qacc_warmstart, d_->qacc_warmstart + m_->nv);
  forward_current_ = GuardedForward(m_.get(), d_.get(), reason);
  if (!forward_current_) return false;
  // The contact force on the workpiece in world coordinates: the contact frame's rows are the
  // normal (from geom1 to geom2) and two tangents; the force pushes geom2 along the normal.
  // f_true_N sums its component along −z (the controlled direction), f_normal_N_ the normal
  // components.
  double f_z = 0.0, f_n = 0.0;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const bool wp1 = is_workpiece_geom_[c.geom1] != 0, wp2 = is_workpiece_geom_[c.geom2] != 0;
    if (!((is_tool_geom_[c.geom1] && wp2) || (is_tool_geom_[c.geom2] && wp1))) continue;
    mjtNum w[6];
    mj_contactForce(m_.get(), d_.get(), i, w);
    const double on_geom2_z = c.frame[2] * w[0] + c.frame[5] * w[1] + c.frame[8] * w[2];
    f_z -= wp2 ? on_geom2_z : -on_geom2_z;
    f_n += w[0];
  }
  reading_.f_true_N = f_z;
  f_normal_N_ = f_n;
  if (sensor_adr_ >= 0) {
    // The force sensor gives the force on the sensed subtree from its parent, in the site
    // frame. Rotated to world, its z component is the subtree's weight minus the contact force
    // (at rest); subtracting it from the static weight (the tare of a sensor zeroed in free air)
    // leaves the pressing force, plus whatever inertial force accelerating the subtree takes.
    const mjtNum* fs = d_->sensordata + sensor_adr_;
    const mjtNum* R = d_->site_xmat + 9 * site_id_;
    const double fz_world = R[6] * fs[0] + R[7] * fs[1] + R[8] * fs[2];
    const double weight = m_->body_subtreemass[sensed_body_] * (-m_->opt.gravity[2]);
    reading_.f_sensor_N = weight - fz_world;
  }
  AfterForward(x_path_m);
  return true;
}

AdvanceResult MujocoPlant::Advance(Tick k, double x_c_m, double z_c_m, const PathState& path) {
  AdvanceResult r;
  const double dt = m_->opt.timestep;
  const int warnings_before = DivergenceWarningCount(d_.get());
  for (int i = 0; i < n_sub_; ++i) {
    if (i == delay_steps_) BeginTick(k, x_c_m, z_c_m);
    const double t = TickTime(k, period_s_) + i * dt;
    // With a command delay, the servo's update for the first step came before the reading's
    // forward pass (below), so that step steps on exactly what the pass evaluated.
    const bool updated_before_read = i == 0 && delay_steps_ > 0;
    if (!updated_before_read) BeforeStep(t, x_c_m, z_c_m, path.x_m + path.speed_m_per_s * (i * dt));
    const bool reuse = i == 0 && forward_current_ && reuse_forward_;
    // The reading's pass is this step's, solved from the warm start it found; it left its own
    // solution as the warm start. A plain mj_step, and the record of this step, start from the
    // one it found, so that they solve what the pass solved.
    const bool pass_is_step = updated_before_read && forward_current_;
    const int nv = m_->nv;
    if (pass_is_step) {
      warm_start_left_.assign(d_->qacc_warmstart, d_->qacc_warmstart + nv);
      mju_copy(d_->qacc_warmstart, warm_start_found_.data(), nv);
    }
    if (steps_) RecordedInputs().Append(m_.get(), d_.get(), steps_);
    if (pass_is_step && reuse && StepReusesForward(m_.get()))
      mju_copy(d_->qacc_warmstart, warm_start_left_.data(), nv);
    forward_current_ = false;
    const int valid = !reuse                ? mjSTAGE_NONE
                      : updated_before_read ? mjSTAGE_ACC
                                            : BeforeStepChanges() - 1;
    std::string err;
    const bool stepped = reuse_forward_ ? GuardedStepFrom(m_.get(), d_.get(), valid, &err)
                                        : GuardedStep(m_.get(), d_.get(), &err);
    if (!stepped) {
      r.ok = false;
      r.reason = "MuJoCo error: " + err;
      return r;
    }
    if (DivergenceWarningCount(d_.get()) != warnings_before) {
      r.ok = false;
      r.reason = "MuJoCo reported " + FirstDivergenceWarning(d_.get()) +
                 " (a bad number in the state; MuJoCo reset the simulation)";
      return r;
    }
    for (int j = 0; j < m_->nv; ++j) {
      if (!(std::fabs(d_->qvel[j]) < kMaxSpeed)) {
        r.ok = false;
        const char* joint = mj_id2name(m_.get(), mjOBJ_JOINT, m_->dof_jntid[j]);
        char buf[200];
        std::snprintf(buf, sizeof(buf),
                      "joint %s moves at %.4g (m/s or rad/s), beyond the "
                      "sanity bound %g",
                      joint ? joint : "?", d_->qvel[j], kMaxSpeed);
        r.reason = buf;
        return r;
      }
    }
  }
  // Invariant: n_sub steps advance the physics by exactly one control period.
  if (std::fabs(d_->time - TickTime(k + 1, period_s_)) > 1e-9 * (1.0 + d_->time))
    throw std::logic_error("physics time " + std::to_string(d_->time) + " != t_{k+1}");
  BeforeRead(TickTime(k + 1, period_s_));
  const double x_path_next = path.x_m + path.speed_m_per_s * period_s_;
  if (delay_steps_ > 0) BeforeStep(TickTime(k + 1, period_s_), x_c_m, z_c_m, x_path_next);
  if (!ForwardAndRead(x_path_next, &r.reason)) {
    r.ok = false;
    r.reason = "MuJoCo error: " + r.reason;
  }
  return r;
}

}  // namespace fb
