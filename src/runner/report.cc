#include "runner/report.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "control/plugin_loader.h"
#include "control/registry.h"
#include "core/build_info.h"
#include "metrics/force_metrics.h"
#include "metrics/metrics_params.h"
#include "metrics/stability.h"

namespace fb {
namespace {

using nlohmann::ordered_json;

// NaN (a metric with no value, e.g. no contact) is written as null.
ordered_json Num(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

ordered_json ForceJson(const ForceMetrics& m) {
  ordered_json c;
  c["t_contact_s"] = Num(m.contact.t_contact_s);
  c["peak_force_N"] = Num(m.contact.peak_force_N);
  c["overshoot_pct"] = Num(m.contact.overshoot_pct);
  c["rise_time_s"] = Num(m.contact.rise_time_s);
  c["settling_time_s"] = Num(m.contact.settling_time_s);
  ordered_json t;
  t["rmse_N"] = Num(m.tracking.rmse_N);
  t["mae_N"] = Num(m.tracking.mae_N);
  t["max_abs_err_N"] = Num(m.tracking.max_abs_err_N);
  t["mean_err_N"] = Num(m.tracking.mean_err_N);
  t["iae_N_s"] = Num(m.tracking.iae_N_s);
  t["samples"] = m.tracking.samples;
  ordered_json l;
  l["count"] = m.losses.count;
  l["total_time_s"] = m.losses.total_time_s;
  ordered_json o;
  o["contact"] = c;
  o["tracking"] = t;
  o["contact_losses"] = l;
  return o;
}

ordered_json StatsJson(const SeriesStats& s) {
  ordered_json o;
  o["min"] = Num(s.min);
  o["mean"] = Num(s.mean);
  o["max"] = Num(s.max);
  return o;
}

ordered_json WindowJson(const Window& w) { return ordered_json::array({w.t0_s, w.t1_s}); }

ordered_json StabilityJson(const Stability& s) {
  ordered_json o;
  o["verdict"] = VerdictName(s.verdict);
  o["reason"] = s.reason;
  o["start_segment_s"] = WindowJson(s.start);
  o["end_segment_s"] = WindowJson(s.end);
  o["error_envelope_start_N"] = Num(s.envelope_start_N);
  o["error_envelope_end_N"] = Num(s.envelope_end_N);
  o["oscillation_amplitude_start_N"] = Num(s.amplitude_start_N);
  o["oscillation_amplitude_end_N"] = Num(s.amplitude_end_N);
  o["oscillation_amplitude_min_N"] = Num(s.amplitude_min_N);
  o["oscillation_growth"] = Num(s.growth);
  o["sign_changes"] = s.sign_changes;
  o["frequency_Hz"] = Num(s.frequency_Hz);
  o["contact_losses_tracking"] = s.contact_losses;
  o["within_band_at_end"] = s.within_band_at_end;
  return o;
}

}  // namespace

MetricsConfig MetricsConfigOf(const Scenario& s) {
  const double duration = s.task.duration_s;
  const double t_track = s.task.tracking_start_s;
  const MetricsParams& mp = s.metrics.As<MetricsParams>();
  MetricsConfig cfg;
  cfg.contact_threshold_N = mp.contact_threshold_N;
  cfg.settling_band_pct = mp.settling_band_pct;
  cfg.contact = Window{0.0, t_track};
  cfg.tracking = Window{std::min(duration, t_track + mp.settling_allowance_s), duration};
  cfg.period_s = s.period_s();
  return cfg;
}

double ShortestJudgedDuration(const Scenario& s) {
  const MetricsParams& mp = s.metrics.As<MetricsParams>();
  // The window starts here once the run lasts past it (MetricsConfigOf clips it to the end).
  const double from = s.task.tracking_start_s + mp.settling_allowance_s;
  return TickTime(ShortestJudgedTicks(from, s.period_s(), mp.stability), s.period_s());
}

namespace {

// The approach: from the start until the first true contact (all of the contact window when
// the tool never touched), where |Δf| is as large as it gets.
Window ApproachOf(const ForceMetrics& truth, const MetricsConfig& cfg) {
  return Window{
      0.0, std::isfinite(truth.contact.t_contact_s) ? truth.contact.t_contact_s : cfg.contact.t1_s};
}

}  // namespace

void ComputeRunMetrics(const Scenario& s, const std::vector<std::string>& telemetry_names,
                       RunResult* r) {
  const MetricsConfig cfg = MetricsConfigOf(s);
  const std::vector<double> t = r->series.Column("t_s");
  const std::vector<double> f_d = r->series.Column("f_d_N");
  const std::vector<double> f_true = r->series.Column("f_true_N");
  r->force_true = ComputeForceMetrics(t, f_true, f_d, cfg);
  r->force_measured = ComputeForceMetrics(t, r->series.Column("f_meas_N"), f_d, cfg);
  r->stability = ComputeStability(t, f_true, f_d, cfg, s.metrics.As<MetricsParams>().stability);
  const Window approach = ApproachOf(r->force_true, cfg);
  r->telemetry.clear();
  for (const std::string& name : telemetry_names) {
    const std::vector<double> x = r->series.Column(name);
    r->telemetry.push_back(TelemetryStats{name, StatsOver(t, x, approach),
                                          StatsOver(t, x, cfg.contact),
                                          StatsOver(t, x, cfg.tracking)});
  }
}

ordered_json MetricsJson(const Scenario& s, const RunResult& r, int substeps,
                         const std::vector<std::string>& effort_names) {
  const double T = s.period_s();
  const MetricsConfig cfg = MetricsConfigOf(s);
  ordered_json m;
  m["schema_version"] = kMetricsSchemaVersion;
  m["name"] = s.name;
  ordered_json out;
  out["status"] = OutcomeName(r.outcome);
  out["tick"] = r.end_tick;
  out["t_s"] = TickTime(r.end_tick, T);
  out["reason"] = r.reason;
  m["outcome"] = out;
  ordered_json ctl;
  ctl["type"] = s.controller.type;
  if (!s.controller.mode.empty()) ctl["mode"] = s.controller.mode;
  ctl["preset"] = s.controller.preset;
  // The values a scaled preset resolved to for this task.
  if (!s.controller.scaled.empty()) {
    ordered_json sc;
    for (const ScaledPresetValue& v : s.controller.scaled)
      sc[v.name] = {{"value", v.value}, {"factor", v.factor}, {"rule", v.rule}};
    ctl["preset_scaled"] = sc;
  }
  const ControllerEntry* entry = FindController(s.controller.type);
  if (entry->origin != "built-in") {
    ctl["plugin"] = entry->origin;
    // A rebuilt plugin keeps its path: its bytes tell the builds apart (a baseline compares it).
    ctl["plugin_sha256"] = LoadedPluginSha256(entry->origin);
  }
  for (const auto& [k, v] : entry->derived(s.controller.config, T))
    std::visit([&, key = k](auto x) { ctl[key] = x; }, v);
  m["controller"] = ctl;
  ordered_json windows;
  windows["approach_s"] = WindowJson(ApproachOf(r.force_true, cfg));
  windows["contact_s"] = WindowJson(cfg.contact);
  windows["tracking_s"] = WindowJson(cfg.tracking);
  m["windows"] = windows;
  m["force_true"] = ForceJson(r.force_true);
  m["force_measured"] = ForceJson(r.force_measured);
  m["stability"] = StabilityJson(r.stability);

  ordered_json tel = ordered_json::object();
  for (const TelemetryStats& ts : r.telemetry) {
    ordered_json w;
    w["approach"] = StatsJson(ts.approach);
    w["contact"] = StatsJson(ts.contact);
    w["tracking"] = StatsJson(ts.tracking);
    tel[ts.name] = w;
  }
  m["telemetry"] = tel;
  ordered_json eff = ordered_json::object();
  for (const std::string& name : effort_names) eff["peak_" + name] = PeakAbs(r.series.Column(name));
  m["effort"] = eff;
  ordered_json warn;
  warn["count"] = r.mujoco_warnings.size();
  warn["messages"] = r.mujoco_warnings;
  m["mujoco_warnings"] = warn;
  m["key_frames"] = KeyFramesJson(r);

  ordered_json c;
  c["forcebench_version"] = kVersion;
  c["git_revision"] = GitRevision();
  c["mujoco_version"] = mj_version();
  c["build_type"] = kBuildType;
  c["compiler"] = kCompiler;
  c["seed"] = s.seed;
  c["ticks"] = r.series.rows();
  c["substeps_per_tick"] = substeps;
  c["physics_steps"] = r.timing.physics_steps;
  m["context"] = c;
  ordered_json timing;
  timing["wall_time_s"] = r.timing.wall_time_s;
  timing["cpu_time_s"] = r.timing.cpu_time_s;
  timing["steps_per_second"] = r.timing.steps_per_second;
  timing["real_time_factor"] = r.timing.real_time_factor;
  if (r.key_frames_status == "written") timing["key_frames_wall_time_s"] = r.key_frames.wall_time_s;
  m["timing"] = timing;
  return m;
}

ordered_json FramesContextJson(const FrameStats& f, const std::string& video) {
  ordered_json j;
  j["frames_written"] = f.frames_written;
  j["folder"] = "frames";
  j["video"] = video.empty() ? ordered_json(nullptr) : ordered_json(video);
  return j;
}

ordered_json FramesTimingJson(const FrameStats& f) {
  // End to end (simulation, rendering, encoding, writing), and per frame.
  ordered_json j;
  j["end_to_end_frames_per_s"] = f.frames_per_s;
  j["wall_time_s"] = f.wall_time_s;
  j["render_s_per_frame"] = f.render_s_per_frame;
  j["encode_s_per_frame"] = f.encode_s_per_frame;
  return j;
}

ordered_json KeyFramesJson(const RunResult& r) {
  ordered_json j;
  j["status"] = r.key_frames_status;
  j["reason"] = r.key_frames_reason;
  ordered_json list = ordered_json::array();
  for (const KeyFrame& k : r.key_frames.frames) {
    ordered_json e;
    e["moment"] = KeyMomentName(k.moment);
    e["tick"] = k.tick;
    e["t_s"] = k.text.t_s;
    e["f_true_N"] = k.text.f_true_N;
    e["f_d_N"] = k.text.f_d_N;
    e["file"] = std::string("key_frames/") + KeyMomentName(k.moment) + ".png";
    list.push_back(e);
  }
  j["frames"] = list;
  j["contact_sheet"] =
      r.key_frames.sheet_png.empty() ? ordered_json(nullptr) : ordered_json("contact_sheet.png");
  return j;
}

}  // namespace fb
