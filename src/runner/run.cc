#include "runner/run.h"

#include <chrono>
#include <sstream>

#include "control/registry.h"
#include "core/errors.h"
#include "plant/mujoco_guard.h"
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
  os << "MuJoCo warnings: " << warnings.size() << "\n";
  for (const std::string& w : warnings) os << "  " << w << "\n";
  return os.str();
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
