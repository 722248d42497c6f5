// Shared machinery of MuJoCo plants: model ownership, the substep loop with divergence guards,
// the one contact-force sum (f_true_N, see plant.h) and force-sensor reading. Subclasses add the
// servo and the workpiece.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "plant/plant.h"

namespace fb {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// Id lookups that throw InputError naming the model and the missing element.
int RequireId(const mjModel* m, mjtObj type, const char* name, const std::string& model_name);

// Scales the masses and inertias of body and its descendants so that the subtree weighs
// mass_kg (call mj_setConst afterwards).
void SetSubtreeMass(mjModel* m, int body, double mass_kg);

// What a physics step of a plant reads besides the state, as MujocoPlant::RecordSteps records
// it: ctrl (nu), qfrc_applied (nv), mocap_pos (3 nmocap), qacc_warmstart (nv) and, for a plant
// that changes its model as it goes (with_model: BeforeStepChanges() <= mjSTAGE_VEL),
// jnt_stiffness (njnt) and qpos_spring (nq). Apply() writes one record back: a raw mj_step loop
// that applies every record before its step simulates the plant's run bit for bit.
struct StepInputs {
  StepInputs(const mjModel* m, bool with_model);
  int size() const { return nu + 2 * nv + nmocap3 + njnt + nq; }
  void Append(const mjModel* m, const mjData* d, std::vector<mjtNum>* out) const;
  void Apply(const mjtNum* record, mjModel* m, mjData* d) const;
  int nu, nv, nmocap3, njnt, nq;
};

// A plant's model, from MJCF text to what is simulated (see plant/mujoco/mjcf_writeback.h): the
// constructor compiles the base MJCF; the subclass writes the scenario's parameters into m()
// and calls FinishModel(), which writes them back into the text at full precision, compiles
// that text and simulates the result, checked equal bit for bit to the edited model. So
// ModelXml() is exactly the model simulated, whatever other threads compile meanwhile, up to
// the values the plant changes while the run goes on (listed in the text's first comment).
class MujocoPlant : public Plant {
 public:
  // Compiles mjcf (named model_name in messages) and sets its timestep and integrator.
  // period_s / timestep_s must be whole, and command_delay_s a whole number of timesteps below
  // period_s (the scenario loader checks both). Throws InputError.
  MujocoPlant(std::string mjcf, std::string model_name, double period_s, double timestep_s,
              int integrator, double command_delay_s);
  ~MujocoPlant() override;

  PlantReading Read() const override { return reading_; }
  AdvanceResult Advance(Tick k, double x_c_m, double z_c_m, const PathState& path) override;
  std::string ModelXml() const override { return model_xml_; }
  const std::string& ModelName() const override { return model_name_; }
  const mjModel* model() const override { return m_.get(); }
  const mjData* data() const override { return d_.get(); }

  // Simulates m (owned from now on) instead of the plant's own model, e.g. its ModelXml()
  // loaded again, to replay a run; call Reset() next. m must have the same sizes (the plant
  // keeps its element ids); throws InputError otherwise.
  void ReplaceModel(mjModel* m);

  // Instruments, for forcebench bench and the tests: while sink is set, every physics step
  // appends what it steps with to *sink (StepInputs' layout); reuse_forward(false) steps every
  // substep with plain mj_step instead of reusing the forward pass at t_k (BeforeStepChanges),
  // which must give the same run bit for bit.
  void RecordSteps(std::vector<mjtNum>* sink) { steps_ = sink; }
  void set_reuse_forward(bool on) { reuse_forward_ = on; }
  // The layout of one recorded step of this plant.
  StepInputs RecordedInputs() const {
    return StepInputs(m_.get(), BeforeStepChanges() <= mjSTAGE_VEL);
  }

 protected:
  // Called once a tick with the new command, before the first physics step that follows it:
  // the tick's first, or with a command delay of d steps its step d.
  virtual void BeginTick(Tick /*k*/, double /*x_c_m*/, double /*z_c_m*/) {}
  // Called before every physics step with the time at the start of that step (with a command
  // delay, the tick's first step's call comes before the forward pass that reads t_k).
  virtual void BeforeStep(double t_s, double x_c_m, double z_c_m, double x_path_m) = 0;
  // The earliest MuJoCo stage whose inputs BeforeStep changes (see Workpiece::ChangedStage;
  // setting ctrl changes mjSTAGE_ACC's). The first step of a tick reuses the stages before it
  // from the forward pass that read t_k, so reading the state costs no second position and
  // velocity pass, and the result is the same bit for bit.
  virtual mjtStage BeforeStepChanges() const = 0;
  // Before the forward pass that reads the state at t_k (the workpiece's Workpiece::BeforeRead).
  virtual void BeforeRead(double /*t_s*/) {}
  // Fills reading_.x_m/z_m and the extras after a forward pass.
  virtual void AfterForward(double x_path_m) = 0;

  // Forward pass at the current state, then contact force and sensor into reading_: f_true_N
  // is the sum over tool-workpiece contacts of the force on the workpiece along −z, and
  // f_normal_N() the sum of the normal forces' magnitudes. Returns false (and sets *reason) on
  // a MuJoCo error.
  bool ForwardAndRead(double x_path_m, std::string* reason);
  // The sum of the tool-workpiece contacts' normal forces at the last ForwardAndRead [N]; equal
  // to f_true_N where the contact normal is vertical.
  double f_normal_N() const { return f_normal_N_; }

  // Geoms whose contacts count as tool-workpiece contact.
  void SetContactGeoms(const std::vector<int>& tool_geoms, const std::vector<int>& workpiece_geoms);
  // The force sensor and the body whose subtree hangs below it (for the gravity tare).
  void SetForceSensor(int sensor_id, int site_id, int sensed_body_id);
  // Ends the constructor's edits of m(): writes them into the MJCF, compiles it and from then
  // on simulates that compile (m() and d() change). runtime_note says which values the plant
  // changes while a run goes on; it heads the text as a comment. Throws std::logic_error when
  // the text does not reproduce the edited model.
  void FinishModel(const std::string& runtime_note);

  mjModel* m() { return m_.get(); }
  mjData* d() { return d_.get(); }
  const mjModel* m() const { return m_.get(); }
  const mjData* d() const { return d_.get(); }
  double period_s() const { return period_s_; }
  const std::string& model_name() const { return model_name_; }

  PlantReading reading_;

 private:
  std::unique_ptr<mjModel, MjModelDeleter> m_;
  std::unique_ptr<mjData, MjDataDeleter> d_;
  std::unique_ptr<mjModel, MjModelDeleter> base_;  // the base compile, until FinishModel
  std::string model_name_;
  std::string model_xml_;  // the base MJCF until FinishModel, then the MJCF simulated
  double period_s_;
  int n_sub_;
  int delay_steps_ = 0;  // command_delay_s in physics steps, below n_sub_
  // With a delay: the solver's warm start the reading's forward pass found, and the one it left.
  std::vector<mjtNum> warm_start_found_, warm_start_left_;
  std::vector<char> is_tool_geom_, is_workpiece_geom_;  // by geom id
  double f_normal_N_ = 0.0;
  bool reuse_forward_ = true;
  std::vector<mjtNum>* steps_ = nullptr;
  bool forward_current_ = false;  // d_ holds a forward pass at its state (ForwardAndRead)
  int sensor_adr_ = -1, site_id_ = -1, sensed_body_ = -1;
};

}  // namespace fb
