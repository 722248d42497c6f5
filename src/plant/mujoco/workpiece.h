// The workpiece a plant presses on, kept apart from the plant: an MJCF fragment pasted into the
// plant's model, plus what the workpiece does while the run goes on. The spring plate
// (plant/spring_plate/) is the paper's §IV environment; the steel tape of §V (plant/tape/)
// plugs in the same way. Adding a workpiece type is one folder implementing Workpiece plus a
// row in plant/registry.cc.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace fb {

// Pieces of MJCF, each the *children* of the section it names (no enclosing tags), to be
// pasted into the host model's sections of the same names.
struct MjcfFragment {
  std::string asset;      // <asset>: materials
  std::string defaults;   // <default>: e.g. the tape's <default class="tape"> block
  std::string worldbody;  // <worldbody>: the workpiece's bodies and fixed geoms
  std::string contact;    // <contact>: tool-workpiece <pair>s
  std::string tendon;     // <tendon>: e.g. the tape's support spring (elastic supports)
  std::string equality;   // <equality>: e.g. the tape's far clamp weld (clamped support)
  std::string actuator;   // <actuator>
  std::string sensor;     // <sensor>: e.g. the tape's tendon length / far-end position probes
  // Geoms that count as the workpiece surface (for MujocoPlant::SetContactGeoms).
  std::vector<std::string> surface_geoms;
  // The tape: its hinge joints, near end first (tape_hinge0 .. tape_hinge<N-1>).
  std::vector<std::string> hinge_joints;
  // The tape: mocap body carrying the spring base, moved by the plant ("" when support =
  // clamped).
  std::string stage_mocap_body;
};

class Workpiece {
 public:
  virtual ~Workpiece() = default;

  // The MJCF pieces, with the contact <pair>s between the tool geom "roller" and the surface.
  virtual const MjcfFragment& Fragment() const = 0;
  // Finds its elements in the compiled model and writes its run-time parameters (masses,
  // stiffness) into m. The arm calls mj_setConst afterwards. Throws InputError.
  virtual void Bind(mjModel* m, const std::string& model_name) = 0;
  // Before every physics step, at time t [s], with the path coordinate x_path the reference has
  // reached [m].
  virtual void BeforeStep(mjModel* m, mjData* d, double t_s, double x_path_m) const = 0;
  // Before the forward pass that reads the state at a tick's time t_k [s]: the inputs that are
  // a function of time alone (a stage's prescribed motion), set as BeforeStep(t_k) sets them, so
  // that the reading sees the workpiece at t_k and the tick's first BeforeStep(t_k) changes none
  // of them (bit for bit). Default: nothing.
  virtual void BeforeRead(mjModel* /*m*/, mjData* /*d*/, double /*t_s*/) const {}
  // The earliest MuJoCo stage whose inputs BeforeStep changes beyond what BeforeRead set:
  // mjSTAGE_POS when it moves anything (a mocap body), mjSTAGE_VEL when it changes what the
  // velocity stage reads (the passive forces' joint stiffness or spring rest position),
  // mjSTAGE_ACC when it changes only what the acceleration stage reads (qfrc_applied). A tick's
  // first physics step recomputes from there on, reusing the forward pass that read the state
  // at t_k.
  virtual mjtStage ChangedStage() const = 0;
  // The workpiece's initial state, written into d after mj_resetData (default: the model's
  // qpos0, which is what mj_resetData leaves).
  virtual void ResetState(const mjModel* /*m*/, mjData* /*d*/) const {}

  // Heights the roller works at above world x (a plant whose tool does not travel: at path
  // coordinate x) [m]: the surface at rest (*hi), where the plant starts the roller's approach,
  // and the lowest it is expected to yield to under the force f (*lo), for the arm's reach check.
  virtual void SurfaceBand(double x_m, double force_N, double* lo_m, double* hi_m) const = 0;
  // The JSON pointer to name when the surface's shape takes the path out of the arm's reach.
  virtual std::string ShapePointer() const = 0;

  // Extra per-tick columns (names carry units) and their values at the current state; x is
  // the roller's x (a plant whose tool does not travel: the path coordinate) [m].
  virtual const std::vector<std::string>& ExtraNames() const = 0;
  virtual void Extras(const mjModel* m, const mjData* d, double x_m, double* out) const = 0;

  // One sentence for model.xml's comment: what BeforeStep and ResetState change at run time.
  virtual std::string RuntimeNote() const = 0;
};

// host with the fragment's pieces pasted in: worldbody pieces on the line after the host's
// kWorkpieceMarker when it has one (so the host decides where the workpiece's bodies come in
// its body order), else before </worldbody>; defaults before the last </default>; every other
// piece into its section (created before </mujoco> when the host has none).
constexpr const char* kWorkpieceMarker = "<!-- the workpiece -->";
std::string MergeFragment(std::string host, const MjcfFragment& f);

// The text of models/<file> with the workpiece's fragment merged in; throws InputError naming
// the model file when the workpiece does not fit it.
std::string ModelWithWorkpiece(const std::string& file, const Workpiece& wp);

// The ids of the fragment's surface geoms in m; throws InputError naming a missing one.
std::vector<int> SurfaceGeomIds(const mjModel* m, const MjcfFragment& f,
                                const std::string& model_name);

}  // namespace fb
