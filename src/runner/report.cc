#include "runner/report.h"

#include <mujoco/mujoco.h>

#include <cmath>

#include "control/registry.h"
#include "core/build_info.h"
#include "metrics/force_metrics.h"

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

}  // namespace

ordered_json BuildMetrics(const Scenario& s, const Series& series, const RunContext& cx) {
  const double T = s.period_s();
  const double duration = s.task.Num("duration_s");
  const double t_track = s.task.Num("tracking_start_s");
  MetricsConfig cfg;
  cfg.contact_threshold_N = s.metrics.Num("contact_threshold_N");
  cfg.settling_band_pct = s.metrics.Num("settling_band_pct");
  cfg.contact = Window{0.0, t_track};
  cfg.tracking =
      Window{std::min(duration, t_track + s.metrics.Num("settling_allowance_s")), duration};
  cfg.period_s = T;

  const std::vector<double> t = series.Column("t_s");
  const std::vector<double> f_d = series.Column("f_d_N");

  ordered_json m;
  m["schema_version"] = kSchemaVersion;
  m["name"] = s.name;
  ordered_json out;
  out["status"] = cx.outcome;
  out["tick"] = cx.end_tick;
  out["t_s"] = cx.end_time_s;
  out["reason"] = cx.reason;
  m["outcome"] = out;
  ordered_json ctl;
  ctl["type"] = s.controller.type;
  if (!s.controller.mode.empty()) ctl["mode"] = s.controller.mode;
  ctl["preset"] = s.controller.preset;
  for (const auto& [k, v] : FindController(s.controller.type)->derived(s.controller.values, T))
    ctl[k] = v;
  m["controller"] = ctl;
  const ForceMetrics truth = ComputeForceMetrics(t, series.Column("f_true_N"), f_d, cfg);
  // The approach: from the start until the first true contact (all of the contact window when
  // the tool never touched), where |Δf| is as large as it gets.
  const Window approach{
      0.0, std::isfinite(truth.contact.t_contact_s) ? truth.contact.t_contact_s : cfg.contact.t1_s};
  ordered_json windows;
  windows["approach_s"] = WindowJson(approach);
  windows["contact_s"] = WindowJson(cfg.contact);
  windows["tracking_s"] = WindowJson(cfg.tracking);
  m["windows"] = windows;
  m["force_true"] = ForceJson(truth);
  m["force_measured"] = ForceJson(ComputeForceMetrics(t, series.Column("f_meas_N"), f_d, cfg));

  ordered_json tel;
  for (const std::string& name : cx.telemetry_names) {
    const std::vector<double> x = series.Column(name);
    ordered_json w;
    w["approach"] = StatsJson(StatsOver(t, x, approach));
    w["contact"] = StatsJson(StatsOver(t, x, cfg.contact));
    w["tracking"] = StatsJson(StatsOver(t, x, cfg.tracking));
    tel[name] = w;
  }
  m["telemetry"] = tel;
  ordered_json eff;
  for (const std::string& name : cx.effort_names)
    eff["peak_" + name] = PeakAbs(series.Column(name));
  m["effort"] = eff;

  ordered_json c;
  c["schema_version"] = kSchemaVersion;
  c["forcebench_version"] = kVersion;
  c["git_revision"] = kGitRevision;
  c["mujoco_version"] = mj_version();
  c["build_type"] = kBuildType;
  c["compiler"] = kCompiler;
  c["seed"] = s.seed;
  c["ticks"] = series.rows();
  c["substeps_per_tick"] = cx.substeps;
  c["physics_steps"] = cx.physics_steps;
  c["wall_time_s"] = cx.wall_time_s;
  const double simulated = static_cast<double>(series.rows()) * T;
  c["steps_per_second"] = cx.wall_time_s > 0 ? cx.physics_steps / cx.wall_time_s : 0.0;
  c["real_time_factor"] = cx.wall_time_s > 0 ? simulated / cx.wall_time_s : 0.0;
  m["context"] = c;
  return m;
}

}  // namespace fb
