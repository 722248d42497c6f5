// The workpiece an ArmPlant presses on, kept apart from the arm: an MJCF fragment pasted into
// models/arm.xml, plus what the workpiece does while the run goes on. SpringPlate is the paper's
// §IV environment; the steel tape of §V plugs in the same way (its BuildTapeFragment() makes
// the same MjcfFragment).
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "plant/surface.h"
#include "plant/tape_model.h"
#include "scenario/scenario.h"

namespace fb {

class ArmWorkpiece {
 public:
  virtual ~ArmWorkpiece() = default;

  // The MJCF pieces, with the contact <pair>s between the tool geom "roller" and the surface.
  virtual const MjcfFragment& Fragment() const = 0;
  // Finds its elements in the compiled model and writes its run-time parameters (masses,
  // stiffness) into m. The arm calls mj_setConst afterwards. Throws InputError.
  virtual void Bind(mjModel* m, const std::string& model_name) = 0;
  // Before every physics step, at time t [s].
  virtual void BeforeStep(mjModel* m, mjData* d, double t_s) const = 0;
  // The workpiece's initial state, written into d after mj_resetData (default: the model's
  // qpos0, which is what mj_resetData leaves).
  virtual void ResetState(const mjModel* /*m*/, mjData* /*d*/) const {}

  // Heights the roller works at above world x, for the load-time reach check [m]: the surface
  // at rest (*hi) and the lowest it is expected to yield to under the force f (*lo).
  virtual void SurfaceBand(double x_m, double force_N, double* lo_m, double* hi_m) const = 0;
  // The JSON pointer to name when the surface's shape takes the path out of the arm's reach.
  virtual std::string ShapePointer() const = 0;

  // Extra per-tick columns (names carry units) and their values at the current state; x is
  // the roller's x [m].
  virtual const std::vector<std::string>& ExtraNames() const = 0;
  virtual void Extras(const mjModel* m, const mjData* d, double x_m, double* out) const = 0;

  // One sentence for model.xml's comment: what BeforeStep and ResetState change at run time.
  virtual std::string RuntimeNote() const = 0;
};

// The paper's §IV environment under the arm: a rigid plate on a vertical spring k_e(t) (eq. 47,
// written into the model before every step), its top face shaped like the profile along x —
// one box for plane and slope (exact), a row of thin boxes along the sine, each a chord of it
// (profile_segment_m; the chord error A (2π/λ)² s² / 8 is 1.5 µm at 1 mm). The plate at rest
// has its top face on the profile, which is 0 at the start of the path; a fixture carries the
// plate's weight. The plate spans the path plus plate_overhang_m at both ends.
// The roller-plate contact is frictionless (condim 1): the roller spins freely, so an ideal one
// feels no tangential force. With friction, the roller touching two adjacent chords at once
// cannot roll at both contact points and the friction constraints fight (force spikes of up
// to 8 N and single-tick contact losses at every junction of the sine's boxes).
class SpringPlate final : public ArmWorkpiece {
 public:
  // Reads /workpiece (type spring_plate) and the path extent from /task.
  explicit SpringPlate(const Scenario& s);

  const MjcfFragment& Fragment() const override { return fragment_; }
  void Bind(mjModel* m, const std::string& model_name) override;
  void BeforeStep(mjModel* m, mjData* d, double t_s) const override;
  void SurfaceBand(double x_m, double force_N, double* lo_m, double* hi_m) const override;
  std::string ShapePointer() const override { return "/workpiece/profile"; }
  const std::vector<std::string>& ExtraNames() const override { return extra_names_; }
  void Extras(const mjModel* m, const mjData* d, double x_m, double* out) const override;
  std::string RuntimeNote() const override;

  const SurfaceProfile& profile() const { return profile_; }
  const SpringStiffness& stiffness() const { return stiffness_; }

 private:
  SpringPlateParams w_;
  SpringStiffness stiffness_;
  SurfaceProfile profile_;
  MjcfFragment fragment_;
  int plate_body_ = -1, plate_jnt_ = -1, plate_qpos_ = -1, plate_dof_ = -1;
  std::vector<std::string> extra_names_;
};

// host with the fragment's pieces pasted in: worldbody pieces before </worldbody>, defaults
// before the last </default>, every other piece into its section (created before </mujoco>
// when the host has none).
std::string MergeFragment(std::string host, const MjcfFragment& f);

}  // namespace fb
