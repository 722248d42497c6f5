// The steel tape of paper §V as the workpiece under the 2-DOF arm: the hinged chain
// of tape_model.h pasted into models/arm.xml, with contact pairs to the arm's geom "roller".
//
// Placement: /workpiece clamp_x_m and top_z_m put the tape in the world (the defaults, −0.25 m
// and 0, centre the 0.5 m tape on x = 0, the arm's default path start). The whole path, from
// /task/path_start_x_m over path_speed_m_per_s × (duration_s − tracking_start_s), must keep the
// roller on the tape, a roller radius plus kJawClearance_m clear of either end (checked in
// Bind, which reads the radius from the model; InputError naming the /task key).
//
// State: every run starts from the tape's static shape under gravity (ComputeTapeRestPose, a
// heavily damped settle of the tape alone, computed once per plant), not from the straight
// tape, which would sag under its own weight and ring for seconds. moving_elastic moves the
// stage's mocap body before every physics step.
//
// Reach band (SurfaceBand): the rest surface height at x, and below it the static deflection
// under the force at x from Euler-Bernoulli theory (clamped: 3EIL³/(a³b³); elastic supports:
// ClampedSpring) plus the stage amplitude (the surface under the roller moves by at most the
// stage's motion: the spring and the tape are in series).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "plant/mujoco/workpiece.h"
#include "plant/tape/beam_theory.h"
#include "plant/tape/tape_model.h"
#include "plant/tape/tape_params.h"
#include "plant/tape/tape_rest_pose.h"
#include "scenario/scenario.h"

namespace fb {

// How far the roller's rim must stay from either end of the tape (the clamp jaws) [m].
constexpr double kJawClearance_m = 0.01;

class TapeWorkpiece final : public Workpiece {
 public:
  // Reads /workpiece (type tape) and the path extent from /task; computes the rest pose.
  // Throws InputError when the tape does not settle under gravity.
  explicit TapeWorkpiece(const Scenario& s);

  const MjcfFragment& Fragment() const override { return fragment_; }
  // Finds the tape, checks the path against the tape's ends and tabulates the rest surface.
  void Bind(mjModel* m, const std::string& model_name) override;
  void BeforeStep(mjModel* m, mjData* d, double t_s, double x_path_m) const override;
  // The moving stage is a mocap body; the other supports do not change.
  // The moving stage's height is a function of time: BeforeRead puts it at t_k, so BeforeStep
  // changes nothing a tick's first step has not seen (the acceleration stage for every support).
  void BeforeRead(mjModel* m, mjData* d, double t_s) const override { BeforeStep(m, d, t_s, 0.0); }
  mjtStage ChangedStage() const override { return mjSTAGE_ACC; }
  void ResetState(const mjModel* m, mjData* d) const override;
  void SurfaceBand(double x_m, double force_N, double* lo_m, double* hi_m) const override;
  std::string ShapePointer() const override { return "/workpiece/top_z_m"; }
  // tape_surface_z_m (top surface under the roller), tape_deflection_m (below the rest
  // surface there, + down), tape_far_end_z_m (neutral axis at the far end), stage_z_m (the
  // stage above its rest height; 0 unless moving_elastic).
  const std::vector<std::string>& ExtraNames() const override { return extra_names_; }
  void Extras(const mjModel* m, const mjData* d, double x_m, double* out) const override;
  std::string RuntimeNote() const override;

  const TapeParams& params() const { return params_; }
  const TapeRestPose& rest_pose() const { return rest_; }
  // Valid after Bind.
  const TapeBinding& binding() const { return *binding_; }
  // World z of the top surface at rest (under gravity, no tool) above world x [m]; after Bind.
  double RestSurfaceZ(double x_m) const;
  // Beam-theory stiffness under a point load at world x for this support [N/m] (infinite at
  // the clamped ends).
  double BeamStiffness(double x_m) const;

 private:
  TapeParams params_;
  std::string source_;
  double path_lo_m_ = 0.0, path_hi_m_ = 0.0;  // the x range the roller's contact point covers
  MjcfFragment fragment_;
  TapeRestPose rest_;
  std::string model_name_;
  std::unique_ptr<TapeBinding> binding_;
  int tip_site_ = -1;
  double stage_rest_z_m_ = 0.0;
  double rest_x0_m_ = 0.0, rest_dx_m_ = 0.0;  // the rest surface, sampled from x0 every dx
  std::vector<double> rest_z_m_;
  std::vector<std::string> extra_names_;
};

}  // namespace fb
