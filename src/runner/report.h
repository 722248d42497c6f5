// Builds metrics.json (SPEC §7) from a run's recorded series.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "record/series.h"
#include "scenario/scenario.h"

namespace fb {

struct RunContext {
  std::string outcome;  // "completed" | "diverged" | "invalid_output"
  long long end_tick = 0;
  double end_time_s = 0.0;
  std::string reason;
  double wall_time_s = 0.0;
  long long physics_steps = 0;
  int substeps = 0;
  std::vector<std::string> telemetry_names;  // controller telemetry columns
  std::vector<std::string> effort_names;     // actuator effort columns
};

nlohmann::ordered_json BuildMetrics(const Scenario& s, const Series& series, const RunContext& cx);

}  // namespace fb
