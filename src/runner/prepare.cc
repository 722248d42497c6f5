#include <unistd.h>

#include <algorithm>

#include "control/registry.h"
#include "core/errors.h"
#include "plant/mujoco/mujoco_guard.h"
#include "plant/registry.h"
#include "record/output_check.h"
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
const RunEstimate& PreparedRun::estimate() const { return impl_->estimate; }
Plant& PreparedRun::plant() { return *impl_->plant; }

double RunEstimate::DiskBytes(bool with_frames) const {
  return csv_bytes + kSmallFilesBytes + key_frames_bytes + (with_frames ? frames_bytes : 0.0);
}

std::string RunEstimate::DiskDetail(bool with_frames) const {
  std::string d = "timeseries.csv about " + ByteText(csv_bytes);
  if (with_frames && frames > 0)
    d += ", " + std::to_string(frames) + " frames about " + ByteText(frames_bytes);
  return d;
}

double SeriesMemoryLimitBytes() {
  const double cap = 4.0 * 1024 * 1024 * 1024;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return cap;
  return std::min(cap, 0.5 * static_cast<double>(pages) * static_cast<double>(page));
}

RunEstimate EstimateRun(const Scenario& s, Tick ticks, std::size_t cols) {
  RunEstimate e;
  e.rows = ticks;
  e.cols = static_cast<long long>(cols);
  const double values = static_cast<double>(e.rows) * static_cast<double>(e.cols);
  e.series_bytes = values * sizeof(double);
  e.csv_bytes = values * kCsvBytesPerValue;
  const OutputParams& o = s.outputs.As<OutputParams>();
  e.scenario_frames = o.frames || o.video;
  e.frames = FramesIn(ticks, o.frames_per_s, s.period_s());
  e.frames_bytes =
      static_cast<double>(e.frames) * o.frames_width_px * o.frames_height_px * kPngBytesPerPixel;
  // Five key frames and their contact sheet (about two frames' area), when they are on.
  if (o.key_frames)
    e.key_frames_bytes = 7.0 * o.frames_width_px * o.frames_height_px * kPngBytesPerPixel;
  return e;
}

// A run whose series cannot be held is refused here, before anything is written.
void CheckRunMemory(const Scenario& s, const RunEstimate& e) {
  const double limit = SeriesMemoryLimitBytes();
  if (e.MemoryBytes() <= limit) return;
  throw InputError(s.source + ": /task/duration_s: run " + s.name + ": " +
                   NumberText(s.task.duration_s) + " s at a " + NumberText(s.period_s()) +
                   " s control period is " + std::to_string(e.rows) + " rows x " +
                   std::to_string(e.cols) + " columns of time series, about " +
                   ByteText(e.series_bytes) + " in memory (and " + ByteText(e.csv_bytes) +
                   " of CSV text on disk), beyond the limit of " + ByteText(limit) +
                   " for one run (shorten the run or lengthen /control/period_s)");
}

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
  p->estimate = EstimateRun(s, p->ticks, SeriesColumns(*p->controller, *p->plant).size());
  CheckRunMemory(s, p->estimate);
  p->warnings = TakeMujocoWarnings();
  return PreparedRun(std::move(p));
}

}  // namespace fb
