#include "cli/summary.h"

#include <cmath>
#include <string>

#include "control/ahi.h"

namespace fb {
namespace {

double Get(const nlohmann::ordered_json& j, const std::vector<std::string>& path) {
  const nlohmann::ordered_json* p = &j;
  for (const std::string& k : path) {
    if (!p->is_object() || !p->contains(k)) return NAN;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : NAN;
}

std::string Label(const Scenario& s) {
  const std::string& t = s.controller.type;
  if (t == "ahi") {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "ahi(%g)", s.controller.As<AhiParams>().sigma);
    return buf;
  }
  if (!s.controller.mode.empty()) return t + "(" + s.controller.mode + ")";
  return t;
}

}  // namespace

SummaryRow SummaryRowFrom(const Scenario& s, const nlohmann::ordered_json& m) {
  SummaryRow r;
  r.name = s.name;
  r.controller = Label(s);
  r.outcome = m["outcome"]["status"].get<std::string>();
  r.stability = m["stability"]["verdict"].get<std::string>();
  r.overshoot_pct = Get(m, {"force_true", "contact", "overshoot_pct"});
  r.rise_time_s = Get(m, {"force_true", "contact", "rise_time_s"});
  r.rmse_N = Get(m, {"force_true", "tracking", "rmse_N"});
  r.max_abs_err_N = Get(m, {"force_true", "tracking", "max_abs_err_N"});
  r.sigma_approach_mean = Get(m, {"telemetry", "sigma", "approach", "mean"});
  r.sigma_tracking_mean = Get(m, {"telemetry", "sigma", "tracking", "mean"});
  return r;
}

void PrintSummary(const std::vector<SummaryRow>& rows, std::FILE* out) {
  std::fprintf(out, "%-32s %-14s %-10s %-12s %10s %8s %9s %9s %9s %9s\n", "run", "controller",
               "outcome", "stability", "overshoot%", "rise_s", "rmse_N", "maxerr_N", "sig_appr",
               "sig_track");
  // A controller without a σ (PI, most plugins) shows "-" there.
  const auto sigma = [](double v) {
    char buf[32];
    if (std::isnan(v))
      std::snprintf(buf, sizeof(buf), "%9s", "-");
    else
      std::snprintf(buf, sizeof(buf), "%9.5f", v);
    return std::string(buf);
  };
  for (const SummaryRow& r : rows)
    std::fprintf(out, "%-32s %-14s %-10s %-12s %10.2f %8.3f %9.4f %9.4f %s %s\n", r.name.c_str(),
                 r.controller.c_str(), r.outcome.c_str(), r.stability.c_str(), r.overshoot_pct,
                 r.rise_time_s, r.rmse_N, r.max_abs_err_N, sigma(r.sigma_approach_mean).c_str(),
                 sigma(r.sigma_tracking_mean).c_str());
}

}  // namespace fb
