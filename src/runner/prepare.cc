#include "control/registry.h"
#include "core/errors.h"
#include "plant/mujoco/mujoco_guard.h"
#include "plant/registry.h"
#include "record/outputs.h"
#include "record/renderer.h"
#include "runner/prepared.h"
#include "runner/run.h"

namespace fb {

PreparedRun::PreparedRun(std::unique_ptr<PreparedRunImpl> impl) : impl_(std::move(impl)) {}
PreparedRun::PreparedRun(PreparedRun&&) noexcept = default;
PreparedRun& PreparedRun::operator=(PreparedRun&&) noexcept = default;
PreparedRun::~PreparedRun() = default;

const Scenario& PreparedRun::scenario() const { return impl_->scenario; }

PreparedRun Prepare(const Scenario& s) {
  InstallMujocoHandlers();
  TakeMujocoWarnings();  // whatever an earlier call on this thread left belongs to no run
  auto p = std::make_unique<PreparedRunImpl>();
  p->scenario = s;
  const double T = s.period_s();
  p->ticks = TicksIn(s.task.duration_s, T);
  p->substeps = static_cast<int>(ExactRatio(T, s.timestep_s()));
  // Building the plant checks what only the model can tell (model files, names, the arm's
  // reach along the whole path).
  p->plant = MakePlant(s);
  try {
    CheckFrameSettings(p->plant->model(), p->plant->ModelName(),
                       FrameSettingsFrom(s.outputs.As<OutputParams>()), T);
  } catch (const InputError& e) {
    throw InputError(s.source + ": " + e.what());
  }
  p->controller = FindController(s.controller.type)->make(s.controller.config, T);
  p->sensor = std::make_unique<SensorModel>(s.sensor.As<SensorParams>(), T, s.seed);
  p->reference = TaskReferenceFrom(s.task);
  p->warnings = TakeMujocoWarnings();
  return PreparedRun(std::move(p));
}

}  // namespace fb
