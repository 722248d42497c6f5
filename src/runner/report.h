// metrics.json (docs/reference/metrics-json.md) from a run's typed record. Everything but the
// "timing" block is a deterministic function of the scenario, seed and binary, so two runs compare
// equal as they are; "timing" holds the wall-clock figures.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "record/renderer.h"
#include "runner/run.h"
#include "scenario/scenario.h"

namespace fb {

// Version of the metrics.json layout, raised when a block is added or moved: from 2 on the
// "timing" and "mujoco_warnings" blocks, from 3 the "key_frames" block.
inline constexpr int kMetricsSchemaVersion = 3;

// The metric windows and thresholds of s (its /metrics section).
MetricsConfig MetricsConfigOf(const Scenario& s);

// The shortest /task/duration_s [s] that gives s a stability verdict (ShortestJudgedTicks with
// s's tracking window and /metrics keys); 0 when no duration does.
double ShortestJudgedDuration(const Scenario& s);

// Fills r->force_true, r->force_measured, r->stability and r->telemetry from r->series.
void ComputeRunMetrics(const Scenario& s, const std::vector<std::string>& telemetry_names,
                       RunResult* r);

// The metrics.json document of r (after ComputeRunMetrics).
nlohmann::ordered_json MetricsJson(const Scenario& s, const RunResult& r, int substeps,
                                   const std::vector<std::string>& effort_names);

// The frames entries: what was written (context) and how long it took (timing).
nlohmann::ordered_json FramesContextJson(const FrameStats& f, const std::string& video);
nlohmann::ordered_json FramesTimingJson(const FrameStats& f);

// The key_frames block: "written" with the moments, or "off" / "unavailable" / "failed" and
// why (deterministic content; the rendering time goes into timing).
nlohmann::ordered_json KeyFramesJson(const RunResult& r);

}  // namespace fb
