#include "runner/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <thread>

#include "core/errors.h"
#include "plant/mujoco/mujoco_guard.h"
#include "record/outputs.h"
#include "record/renderer.h"
#include "record/result_folder.h"
#include "runner/key_frames.h"
#include "runner/prepared.h"
#include "runner/report.h"

namespace fb {

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kDiverged:
      return "diverged";
    case Outcome::kInvalidOutput:
      return "invalid_output";
    case Outcome::kInterrupted:
      return "interrupted";
  }
  return "?";
}

double ThreadCpuSeconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

namespace {

// Columns every run records, in this order, before telemetry and plant extras.
const std::vector<std::string>& BaseColumns() {
  static const std::vector<std::string> kCols = {"t_s",   "f_true_N", "f_meas_N", "f_d_N",
                                                 "x_d_m", "z_d_m",    "x_c_m",    "z_c_m",
                                                 "x_m",   "z_m",      "status"};
  return kCols;
}

// "dahi exp (paper-sim)": the controller as the frame overlay names it.
std::string ControllerLabel(const Scenario& s) {
  std::string label = s.controller.type;
  if (!s.controller.mode.empty()) label += " " + s.controller.mode;
  if (!s.controller.preset.empty()) label += " (" + s.controller.preset + ")";
  return label;
}

bool WantsKeyFrames(const Scenario& s, const RunOptions& opt) {
  return opt.write && opt.key_frames && s.outputs.As<OutputParams>().key_frames;
}

bool WantsFrames(const Scenario& s, const RunOptions& opt) {
  const OutputParams& o = s.outputs.As<OutputParams>();
  return opt.frames || opt.video || o.frames || o.video;
}

// The frame recorder, when frames are asked for and there is a result folder to put them in.
std::unique_ptr<FrameRecorder> MakeFrameRecorder(const Scenario& s, const Plant& plant,
                                                 const ResultFolder& folder, Tick ticks) {
  FrameSettings fs = FrameSettingsFrom(s.outputs.As<OutputParams>());
  fs.controller = ControllerLabel(s);
  // Encoders beside the simulation thread, leaving it (and llvmpipe) a core.
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  fs.encoder_threads = std::max(1, std::min(2, cores - 1));
  try {
    return std::make_unique<FrameRecorder>(plant.model(), plant.ModelName(), fs, s.period_s(),
                                           ticks, folder.Path("frames"));
  } catch (const InputError& e) {
    throw InputError(s.source + ": " + e.what());  // name the scenario file too
  }
}

}  // namespace

std::vector<std::string> SeriesColumns(const Controller& c, const Plant& p) {
  std::vector<std::string> cols = BaseColumns();
  cols.insert(cols.end(), c.TelemetryNames().begin(), c.TelemetryNames().end());
  cols.insert(cols.end(), p.ExtraNames().begin(), p.ExtraNames().end());
  return cols;
}

RunResult Simulate(PreparedRun& prepared, const RunOptions& opt) {
  PreparedRunImpl& p = *prepared.impl_;
  if (p.simulated) throw std::logic_error("a PreparedRun is simulated at most once");
  p.simulated = true;
  const Scenario& s = p.scenario;
  Plant& plant = *p.plant;
  Controller& ctrl = *p.controller;
  SensorModel& sensor = *p.sensor;
  const TaskReference& ref = p.reference;
  TakeMujocoWarnings();  // from here on, this thread's warnings belong to this run
  RunResult r;
  r.name = s.name;
  r.mujoco_warnings = p.warnings;

  // Configure: everything is allocated here, before the loop.
  const double T = s.period_s();
  const Tick ticks = p.ticks;
  const std::vector<std::string> cols = SeriesColumns(ctrl, plant);
  const std::vector<std::string>& tel_names = ctrl.TelemetryNames();
  const std::vector<std::string>& extra_names = plant.ExtraNames();
  r.series = Series(cols, static_cast<std::size_t>(ticks));
  std::vector<double> row(cols.size(), 0.0);
  std::unique_ptr<ResultFolder> folder;
  std::unique_ptr<FrameRecorder> frames;
  if (WantsFrames(s, opt) && opt.write) {
    folder = std::make_unique<ResultFolder>(opt.out_dir + "/" + s.name);
    frames = MakeFrameRecorder(s, plant, *folder, ticks);
  }
  std::unique_ptr<KeyMomentStates> key;
  if (WantsKeyFrames(s, opt))
    key = std::make_unique<KeyMomentStates>(plant.model(), MetricsConfigOf(s));
  const auto sigma_it = std::find(tel_names.begin(), tel_names.end(), "sigma");
  const std::ptrdiff_t sigma_col = sigma_it == tel_names.end() ? -1 : sigma_it - tel_names.begin();

  ctrl.Reset();
  sensor.Reset();
  plant.Reset();
  const double z_d = plant.InitialZ();
  if (opt.before_first_tick) opt.before_first_tick();
  const auto t_start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuSeconds();
  long long steps = 0;
  const Tick progress_every = std::max<Tick>(1, ticks / 100);

  for (Tick k = 0; k < ticks; ++k) {
    if (opt.stop && opt.stop->load(std::memory_order_relaxed)) {
      r.outcome = Outcome::kInterrupted;
      r.reason = "interrupted before tick " + std::to_string(k);
      break;
    }
    const double t = TickTime(k, T);
    const PlantReading pr = plant.Read();
    const double f_meas = sensor.Sample(pr.f_sensor_N);
    ControlInput in;
    in.t_s = t;
    in.f_e_N = f_meas;
    in.f_d_N = ref.ForceAt(t);
    in.x_d_m = ref.XAt(t);
    in.z_d_m = z_d;
    const ControlOutput out = ctrl.Update(in);

    double* c = row.data();
    *c++ = t;
    *c++ = pr.f_true_N;
    *c++ = f_meas;
    *c++ = in.f_d_N;
    *c++ = in.x_d_m;
    *c++ = in.z_d_m;
    *c++ = out.x_c_m;
    *c++ = out.z_c_m;
    *c++ = pr.x_m;
    *c++ = pr.z_m;
    *c++ = static_cast<double>(out.status);
    const double* tel = ctrl.Telemetry();
    for (std::size_t i = 0; i < tel_names.size(); ++i) *c++ = tel[i];
    const double* extra = plant.Extras();
    for (std::size_t i = 0; i < extra_names.size(); ++i) *c++ = extra[i];
    r.series.AddRow(row.data());
    r.end_tick = k;
    // A frame shows the state at t_k (after tick k-1), read only, with this row's values.
    const FrameText text{t, pr.f_true_N, in.f_d_N, sigma_col >= 0 ? tel[sigma_col] : std::nan("")};
    if (frames && frames->Due(k)) frames->Capture(plant.data(), text);
    if (key) key->Observe(k, plant.data(), text);

    if (out.status != ControlStatus::kOk) {
      r.outcome = Outcome::kInvalidOutput;
      r.reason = "the controller flagged status " + std::to_string(static_cast<int>(out.status)) +
                 (out.status == ControlStatus::kInputNotFinite ? " (input not finite)"
                                                               : " (state not finite)");
      break;
    }
    const AdvanceResult adv =
        plant.Advance(k, out.x_c_m, out.z_c_m, PathState{in.x_d_m, ref.SpeedAt(t)});
    steps += p.substeps;
    if (!adv.ok) {
      r.outcome = Outcome::kDiverged;
      r.reason = adv.reason + " during tick " + std::to_string(k);
      break;
    }
    if (opt.progress && k % progress_every == 0) opt.progress(k, ticks);
  }
  r.timing.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  r.timing.cpu_time_s = ThreadCpuSeconds() - cpu_start;
  r.timing.physics_steps = steps;
  if (r.timing.wall_time_s > 0) {
    r.timing.steps_per_second = static_cast<double>(steps) / r.timing.wall_time_s;
    r.timing.real_time_factor = static_cast<double>(r.series.rows()) * T / r.timing.wall_time_s;
  }
  if (opt.progress) opt.progress(ticks, ticks);
  FrameStats frame_stats;
  std::string video;
  if (frames) {
    frame_stats = frames->Finish();
    r.frames_written = frame_stats.frames_written;
    if (opt.video || s.outputs.As<OutputParams>().video) {
      const std::string why = AssembleVideo(
          frame_stats.dir, s.outputs.As<OutputParams>().frames_per_s, folder->Path("video.mp4"));
      if (why.empty())
        video = "video.mp4";
      else
        r.notes.push_back(why);
    }
  }
  const std::vector<std::string> late = TakeMujocoWarnings();
  r.mujoco_warnings.insert(r.mujoco_warnings.end(), late.begin(), late.end());
  r.model_xml = plant.ModelXml();

  ComputeRunMetrics(s, tel_names, &r);
  if (key && r.outcome != Outcome::kInterrupted)
    RenderRunKeyFrames(s, ControllerLabel(s), plant, *key, &r);
  r.metrics = MetricsJson(s, r, p.substeps, plant.EffortNames());
  if (frames) {
    r.metrics["context"]["frames"] = FramesContextJson(frame_stats, video);
    r.metrics["timing"]["frames"] = FramesTimingJson(frame_stats);
  }
  return r;
}

RunResult RunScenario(const Scenario& s, const RunOptions& opt) {
  PreparedRun p = Prepare(s);
  RunResult r = Simulate(p, opt);
  if (opt.write) WriteResult(s, r, opt.out_dir);
  return r;
}

}  // namespace fb
