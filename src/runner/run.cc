#include "runner/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

#include "control/registry.h"
#include "core/errors.h"
#include "plant/mujoco_guard.h"
#include "record/renderer.h"
#include "record/result_folder.h"
#include "runner/plant_factory.h"
#include "runner/reference.h"
#include "runner/report.h"
#include "sensing/sensor_model.h"

namespace fb {

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kDiverged:
      return "diverged";
    case Outcome::kInvalidOutput:
      return "invalid_output";
  }
  return "?";
}

namespace {

// Columns every run records, in this order, before telemetry and plant extras.
const std::vector<std::string>& BaseColumns() {
  static const std::vector<std::string> kCols = {"t_s",   "f_true_N", "f_meas_N", "f_d_N",
                                                 "x_d_m", "z_d_m",    "x_c_m",    "z_c_m",
                                                 "x_m",   "z_m",      "status"};
  return kCols;
}

std::string RunLog(const Scenario& s, const RunResult& r, int substeps,
                   const std::vector<std::string>& warnings) {
  std::ostringstream os;
  os << "scenario " << s.name << " (from " << s.source << ")\n"
     << "seed " << s.seed << ", period " << s.period_s() << " s, timestep " << s.timestep_s()
     << " s, " << substeps << " substeps per tick\n"
     << "outcome " << OutcomeName(r.outcome) << " at tick " << r.end_tick;
  if (!r.reason.empty()) os << ": " << r.reason;
  os << "\nwall time " << r.wall_time_s << " s\n";
  if (r.frames_written > 0) os << "frames written: " << r.frames_written << "\n";
  for (const std::string& n : r.notes) os << "note: " << n << "\n";
  os << "MuJoCo warnings: " << warnings.size() << "\n";
  for (const std::string& w : warnings) os << "  " << w << "\n";
  return os.str();
}

// "dahi exp (paper-sim)": the controller as the frame overlay names it.
std::string ControllerLabel(const Scenario& s) {
  std::string label = s.controller.type;
  if (!s.controller.mode.empty()) label += " " + s.controller.mode;
  if (!s.controller.preset.empty()) label += " (" + s.controller.preset + ")";
  return label;
}

// The frame recorder, when frames are asked for and there is a result folder to put them in.
std::unique_ptr<FrameRecorder> MakeFrameRecorder(const Scenario& s, const RunOptions& opt,
                                                 const Plant& plant, const ResultFolder* folder,
                                                 Tick ticks) {
  const ParamValues& o = s.outputs;
  if (!(opt.frames || opt.video || o.Bool("frames") || o.Bool("video")) || !folder) return nullptr;
  FrameSettings fs = FrameSettingsFrom(o);
  fs.controller = ControllerLabel(s);
  // Encoders beside the simulation thread, leaving it (and llvmpipe) a core.
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  fs.encoder_threads = std::max(1, std::min(2, cores - 1));
  try {
    return std::make_unique<FrameRecorder>(plant.model(), s.plant.values.Choice("model"), fs,
                                           s.period_s(), ticks, folder->Path("frames"));
  } catch (const InputError& e) {
    throw InputError(s.source + ": " + e.what());  // name the scenario file too
  }
}

nlohmann::ordered_json FramesJson(const FrameStats& f, const std::string& video) {
  nlohmann::ordered_json j;
  j["frames_written"] = f.frames_written;
  j["folder"] = "frames";
  j["video"] = video.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(video);
  // Timing context: end to end (simulation, rendering, encoding, writing), and per frame.
  j["end_to_end_frames_per_s"] = f.frames_per_s;
  j["wall_time_s"] = f.wall_time_s;
  j["render_s_per_frame"] = f.render_s_per_frame;
  j["encode_s_per_frame"] = f.encode_s_per_frame;
  return j;
}

}  // namespace

RunResult RunScenario(const Scenario& s, const RunOptions& opt) {
  InstallMujocoHandlers();
  TakeMujocoWarnings();  // start this run's log clean
  RunResult r;
  r.name = s.name;

  // Configure: everything is allocated here, before the loop.
  std::unique_ptr<ResultFolder> folder;
  if (opt.write) folder = std::make_unique<ResultFolder>(opt.out_dir + "/" + s.name);
  std::unique_ptr<Plant> plant = MakePlant(s);
  const ControllerEntry* entry = FindController(s.controller.type);
  std::unique_ptr<Controller> ctrl = entry->make(s.controller.values, s.period_s());
  SensorModel sensor(SensorParamsFrom(s.sensor), s.period_s(), s.seed);
  const TaskReference ref = TaskReferenceFrom(s.task);
  const double T = s.period_s();
  const Tick ticks = TicksIn(s.task.Num("duration_s"), T);
  const int substeps = static_cast<int>(ExactRatio(T, s.timestep_s()));

  std::vector<std::string> cols = BaseColumns();
  const std::vector<std::string>& tel_names = ctrl->TelemetryNames();
  const std::vector<std::string>& extra_names = plant->ExtraNames();
  cols.insert(cols.end(), tel_names.begin(), tel_names.end());
  cols.insert(cols.end(), extra_names.begin(), extra_names.end());
  r.series = Series(cols, static_cast<std::size_t>(ticks));
  std::vector<double> row(cols.size(), 0.0);
  std::unique_ptr<FrameRecorder> frames = MakeFrameRecorder(s, opt, *plant, folder.get(), ticks);
  const auto sigma_it = std::find(tel_names.begin(), tel_names.end(), "sigma");
  const std::ptrdiff_t sigma_col = sigma_it == tel_names.end() ? -1 : sigma_it - tel_names.begin();

  ctrl->Reset();
  sensor.Reset();
  plant->Reset();
  const double z_d = plant->InitialZ();
  const auto t_start = std::chrono::steady_clock::now();
  long long steps = 0;
  const Tick progress_every = std::max<Tick>(1, ticks / 100);

  for (Tick k = 0; k < ticks; ++k) {
    const double t = TickTime(k, T);
    const PlantReading pr = plant->Read();
    const double f_meas = sensor.Sample(pr.f_sensor_N);
    ControlInput in;
    in.t_s = t;
    in.f_e_N = f_meas;
    in.f_d_N = ref.ForceAt(t);
    in.x_d_m = ref.XAt(t);
    in.z_d_m = z_d;
    const ControlOutput out = ctrl->Update(in);

    double* p = row.data();
    *p++ = t;
    *p++ = pr.f_true_N;
    *p++ = f_meas;
    *p++ = in.f_d_N;
    *p++ = in.x_d_m;
    *p++ = in.z_d_m;
    *p++ = out.x_c_m;
    *p++ = out.z_c_m;
    *p++ = pr.x_m;
    *p++ = pr.z_m;
    *p++ = static_cast<double>(out.status);
    const double* tel = ctrl->Telemetry();
    for (std::size_t i = 0; i < tel_names.size(); ++i) *p++ = tel[i];
    const double* extra = plant->Extras();
    for (std::size_t i = 0; i < extra_names.size(); ++i) *p++ = extra[i];
    r.series.AddRow(row.data());
    r.end_tick = k;
    // The frame shows the state at t_k (after tick k-1), read only, with this row's values.
    if (frames && frames->Due(k))
      frames->Capture(plant->data(), FrameText{t, pr.f_true_N, in.f_d_N,
                                               sigma_col >= 0 ? tel[sigma_col] : std::nan("")});

    if (out.status != ControlStatus::kOk) {
      r.outcome = Outcome::kInvalidOutput;
      r.reason = "the controller flagged status " + std::to_string(static_cast<int>(out.status)) +
                 (out.status == ControlStatus::kInputNotFinite ? " (input not finite)"
                                                               : " (state not finite)");
      break;
    }
    const AdvanceResult adv =
        plant->Advance(k, out.x_c_m, out.z_c_m, PathState{in.x_d_m, ref.SpeedAt(t)});
    steps += substeps;
    if (!adv.ok) {
      r.outcome = Outcome::kDiverged;
      r.reason = adv.reason + " during tick " + std::to_string(k);
      break;
    }
    if (opt.progress && k % progress_every == 0) opt.progress(k, ticks);
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  if (opt.progress) opt.progress(ticks, ticks);
  FrameStats frame_stats;
  std::string video;
  if (frames) {
    frame_stats = frames->Finish();
    r.frames_written = frame_stats.frames_written;
    if (opt.video || s.outputs.Bool("video")) {
      const std::string why =
          AssembleVideo(frame_stats.dir, s.outputs.Num("frames_per_s"), folder->Path("video.mp4"));
      if (why.empty())
        video = "video.mp4";
      else
        r.notes.push_back(why);
    }
  }

  RunContext cx;
  cx.outcome = OutcomeName(r.outcome);
  cx.end_tick = r.end_tick;
  cx.end_time_s = TickTime(r.end_tick, T);
  cx.reason = r.reason;
  cx.wall_time_s = r.wall_time_s;
  cx.physics_steps = steps;
  cx.substeps = substeps;
  cx.telemetry_names = tel_names;
  cx.effort_names = plant->EffortNames();
  r.metrics = BuildMetrics(s, r.series, cx);
  if (frames) r.metrics["context"]["frames"] = FramesJson(frame_stats, video);

  if (folder) {
    const std::vector<std::string> warnings = TakeMujocoWarnings();
    folder->Write("scenario.resolved.json", s.resolved.dump(2) + "\n");
    folder->Write("model.xml", plant->ModelXml());
    folder->Write("timeseries.csv", r.series.ToCsv());
    folder->Write("run.log", RunLog(s, r, substeps, warnings));
    folder->Write("metrics.json", r.metrics.dump(2) + "\n");  // last: marks the run complete
    r.dir = folder->dir();
  }
  return r;
}

}  // namespace fb
