// Sweep files (docs/reference/sweep.md): a strict JSON description of many runs — base scenarios,
// fixed overrides, axes and how they combine, replicates, the metrics of the summary, the Pareto
// objectives and the stability rule. Loading checks the file's own shape; whether the points
// fit the scenarios is checked when the sweep is expanded (expand.h).
#pragma once

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace fb {

inline constexpr int kSweepSchemaVersion = 1;
inline constexpr int kDefaultMaxTasks = 2000;

struct SweepBase {
  std::string file;                // a scenario file (path as resolved), or "" for inline
  std::vector<std::string> only;   // run-name patterns within the file
  nlohmann::json inline_scenario;  // when file is empty
};

enum class AxisKind { kValues, kRange, kSample };
enum class Distribution { kUniform, kLogUniform, kNormal, kChoice };

struct Axis {
  std::string name;     // label in task names and summary columns
  std::string pointer;  // JSON pointer into the scenario
  AxisKind kind = AxisKind::kValues;
  std::vector<nlohmann::json> values;  // kValues; kSample with kChoice
  // kRange
  double from = 0, to = 0;
  int steps = 0;
  bool log = false;
  // kSample
  Distribution dist = Distribution::kUniform;
  double low = 0, high = 0, mean = 0, std = 0;  // uniform/log-uniform; normal
  bool clip = false;
  double clip_low = 0, clip_high = 0;  // normal: draws are clipped into [low, high]
  std::uint64_t seed = 1;
  int count = 0;         // draws in grid/zip mode
  bool integer = false;  // round every point to a whole number
};

enum class Combine { kGrid, kZip, kRandom };

struct SweepMetric {
  std::string name;     // summary column
  std::string pointer;  // into metrics.json
};

struct Objective {
  std::string metric;  // a SweepMetric name
  bool minimise = true;
};

// How a task is classified stable. Either the built-in criterion on the metrics (outcome
// completed, tracking max |error| within a bound, optionally at most so many contact losses)
// or a verdict
// read from metrics.json at `pointer` that must be one of `stable_values`.
struct StabilityRule {
  std::string pointer;  // "" = built-in criterion
  std::vector<std::string> stable_values;
  double max_abs_err_N = 5.0;
  int max_contact_losses = -1;  // < 0: not checked
};

struct SweepSpec {
  std::string source;  // the sweep file
  std::string name;
  std::string description;
  std::vector<SweepBase> bases;
  std::vector<Override> set;
  std::vector<Axis> axes;
  Combine combine = Combine::kGrid;
  int samples = 0;  // random mode
  int replicates = 1;
  std::vector<SweepMetric> metrics;
  std::vector<Objective> objectives;
  StabilityRule stability;
  // Outcomes that are this sweep's results rather than failures (a stability map whose
  // unstable corner diverges): with them, the sweep exits 0 when every task completed or
  // ended in one (kExpectableOutcomes).
  std::vector<std::string> expected_outcomes;
  nlohmann::ordered_json doc;  // the file as loaded (echoed into the sweep folder)
};

// The run outcomes a sweep may declare expected: those a simulation ends in by itself, not a
// worker's crash or error.
inline const std::vector<std::string>& ExpectableOutcomes() {
  static const std::vector<std::string> kOutcomes = {"diverged", "invalid_output"};
  return kOutcomes;
}
// True when the sweep declares outcome a result (/expected_outcomes).
bool IsExpectedOutcome(const SweepSpec& spec, const std::string& outcome);

// Loads and checks a sweep file. Throws InputError "<file>: <ptr>: <message>".
SweepSpec LoadSweepFile(const std::string& path);
SweepSpec LoadSweepJson(const nlohmann::json& doc, const std::string& source);

// The sweep-file reference in Markdown (docs/reference/sweep.md), from the key table the
// loader checks against.
void PrintSweepReference(std::FILE* out);

}  // namespace fb
