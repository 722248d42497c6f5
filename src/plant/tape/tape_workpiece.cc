#include "plant/tape/tape_workpiece.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/text.h"
#include "plant/mujoco/mujoco_guard.h"
#include "plant/mujoco/mujoco_plant.h"

namespace fb {
namespace {

// The rest surface is tabulated this finely along the tape [m]; the sag is smooth, so linear
// interpolation between samples errs by ~(Δx)² w''/8, below a nanometre.
constexpr double kRestSample_m = 1e-3;

}  // namespace

TapeWorkpiece::TapeWorkpiece(const Scenario& s)
    : params_(s.workpiece.As<TapeParams>()), source_(s.source) {
  const TaskParams& t = s.task;
  const double x0 = t.path_start_x_m;
  const double travel = t.PathTravel_m();
  path_lo_m_ = std::min(x0, x0 + travel);
  path_hi_m_ = std::max(x0, x0 + travel);
  fragment_ = BuildTapeFragment(params_, {"roller"});

  // The static shape under gravity, settled at the scenario's timestep (Euler: the settle's
  // heavy damping needs MuJoCo's implicit treatment of joint damping).
  TapeSettleOptions o;
  o.timestep_s = s.timestep_s();
  rest_ = ComputeTapeRestPose(params_, o);
  if (!rest_.settled || !rest_.warnings.empty())
    throw InputErrorAt(s.source, "/workpiece",
                       "the tape does not come to rest under gravity" +
                           (rest_.warnings.empty() ? std::string() : ": " + rest_.warnings[0]));
  extra_names_ = {"tape_surface_z_m", "tape_deflection_m", "tape_far_end_z_m", "stage_z_m"};
}

void TapeWorkpiece::Bind(mjModel* m, const std::string& model_name) {
  model_name_ = model_name;
  binding_ = std::make_unique<TapeBinding>(m, params_, model_name);
  tip_site_ = RequireId(m, mjOBJ_SITE, "tape_tip", model_name);
  if (binding_->stage_mocap() >= 0)
    stage_rest_z_m_ = m->body_pos[3 * RequireId(m, mjOBJ_BODY, "tape_stage", model_name) + 2];

  // The roller's contact point must stay a roller radius plus the jaw clearance inside the tape.
  const int roller = RequireId(m, mjOBJ_GEOM, "roller", model_name);
  const double keep = m->geom_size[3 * roller] + kJawClearance_m;
  const double lo = params_.clamp_x_m + keep, hi = params_.clamp_x_m + params_.length_m - keep;
  const std::string why =
      " m: the roller must stay on the tape, within [" + ShortNumber(lo) + ", " + ShortNumber(hi) +
      "] m (the tape from clamp_x_m = " + ShortNumber(params_.clamp_x_m) +
      " m over length_m = " + ShortNumber(params_.length_m) + " m, less the roller radius and " +
      ShortNumber(kJawClearance_m) + " m clear of the clamps at both ends)";
  if (path_lo_m_ < lo || path_lo_m_ > hi)
    throw InputErrorAt(source_, "/task/path_start_x_m",
                       "the path starts off the tape at x = " + ShortNumber(path_lo_m_) + why);
  if (path_hi_m_ > hi)
    throw InputErrorAt(source_, "/task/path_speed_m_per_s",
                       "the path (path_speed_m_per_s × (duration_s − tracking_start_s)) runs off "
                       "the tape at x = " +
                           ShortNumber(path_hi_m_) + why);

  // The rest surface, from the rest pose in a scratch mjData of this model.
  mjData* d = MakeData(m, model_name);
  ApplyTapeRestPose(m, d, rest_, model_name);
  std::string err;
  if (!TryMujoco([m, d] { mj_kinematics(m, d); }, &err)) {
    mj_deleteData(d);
    throw MujocoError(model_name + ": mj_kinematics: MuJoCo error: " + err);
  }
  const int n = static_cast<int>(std::ceil(params_.length_m / kRestSample_m));
  rest_x0_m_ = params_.clamp_x_m;
  rest_dx_m_ = params_.length_m / n;
  rest_z_m_.resize(n + 1);
  for (int i = 0; i <= n; ++i) rest_z_m_[i] = binding_->TopSurfaceZ(d, rest_x0_m_ + i * rest_dx_m_);
  mj_deleteData(d);
}

std::string TapeWorkpiece::RuntimeNote() const {
  const std::string reset =
      " At reset the tape takes its rest shape under gravity (the angles of its hinges).";
  if (params_.support == TapeSupport::kMovingElastic)
    return "the tape: the stage's height (position of the mocap body tape_stage)." + reset;
  return "the tape: nothing (its support does not move)." + reset;
}

void TapeWorkpiece::BeforeStep(mjModel* /*m*/, mjData* d, double t_s, double /*x_path_m*/) const {
  binding_->BeforeStep(d, t_s);
}

void TapeWorkpiece::ResetState(const mjModel* m, mjData* d) const {
  ApplyTapeRestPose(m, d, rest_, model_name_);
}

double TapeWorkpiece::RestSurfaceZ(double x_m) const {
  const double u =
      std::clamp((x_m - rest_x0_m_) / rest_dx_m_, 0.0, static_cast<double>(rest_z_m_.size() - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(u), rest_z_m_.size() - 2);
  const double s = u - static_cast<double>(i);
  return (1.0 - s) * rest_z_m_[i] + s * rest_z_m_[i + 1];
}

double TapeWorkpiece::BeamStiffness(double x_m) const {
  const double EI = params_.BendingStiffness_N_m2(), L = params_.length_m;
  const double a = std::clamp(x_m - params_.clamp_x_m, 0.0, L);
  if (params_.support == TapeSupport::kClamped) return beam::ClampedClamped(EI, L, a);
  return beam::ClampedSpring(EI, L, a, params_.support_stiffness_N_per_m);
}

void TapeWorkpiece::SurfaceBand(double x_m, double force_N, double* lo_m, double* hi_m) const {
  const double stage =
      params_.support == TapeSupport::kMovingElastic && params_.stage.profile != StageProfile::kNone
          ? params_.stage.amplitude_m
          : 0.0;
  *hi_m = RestSurfaceZ(x_m);
  *lo_m = *hi_m - force_N / BeamStiffness(x_m) - stage;
}

void TapeWorkpiece::Extras(const mjModel* /*m*/, const mjData* d, double x_m, double* out) const {
  out[0] = binding_->TopSurfaceZ(d, x_m);
  out[1] = RestSurfaceZ(x_m) - out[0];
  out[2] = d->site_xpos[3 * tip_site_ + 2];
  out[3] = binding_->stage_mocap() >= 0
               ? d->mocap_pos[3 * binding_->stage_mocap() + 2] - stage_rest_z_m_
               : 0.0;
}

}  // namespace fb
