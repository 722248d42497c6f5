// Baselines: per run, its outcome, what produced it (gate/inputs.h) and chosen metrics (JSON
// pointers into metrics.json), with a tolerance policy, and the comparison of a run set against
// them (docs/reference/baseline.md). A run made from other inputs than the baseline's is one row
// of verdict input-changed naming what changed, before its metrics, which are compared as well.
//
// A value passes when |current − baseline| ≤ abs + rel·|baseline| (numpy's isclose rule), so
// a baseline of 0 with only a relative tolerance admits no change at all. A direction of
// higher_is_worse (lower_is_worse) lets a change beyond the tolerance the other way pass as
// "improved".
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gate/inputs.h"
#include "gate/results.h"
#include "gate/verdict.h"

namespace fb::gate {

enum class Direction { kTwoSided, kHigherIsWorse, kLowerIsWorse };
const char* DirectionName(Direction d);  // two_sided, higher_is_worse, lower_is_worse

struct Tolerance {
  double abs = 0.0;  // in the metric's unit
  double rel = 0.0;  // fraction of |baseline|
  Direction direction = Direction::kTwoSided;
};

// The policy: a default, per-metric policies, and per-run overrides of single fields.
struct TolerancePolicy {
  Tolerance fallback;
  std::map<std::string, Tolerance> metrics;             // pointer -> policy
  std::map<std::string, nlohmann::json> run_overrides;  // run -> {pointer: {abs?, rel?, ...}}
  Tolerance For(const std::string& run, const std::string& pointer) const;
};

struct BaselineRun {
  std::string outcome;                            // /outcome/status
  nlohmann::json inputs;                          // what produced it; null when not recorded
  std::map<std::string, nlohmann::json> metrics;  // pointer -> number, string or null
};

struct Baseline {
  std::string source;      // the file, for messages
  int schema_version = 2;  // 1: made before baselines recorded inputs
  std::string description;
  // The pointers the baseline records, where a run's metrics hold them (/metrics in the file):
  // baseline --update records them again, so a pointer the metrics gain later (schema 2's
  // /stability/verdict) is picked up.
  std::vector<std::string> pointers;
  TolerancePolicy tolerances;
  std::map<std::string, BaselineRun> runs;
};

// Parses a baseline document of schema 1 or 2; throws InputError "<source>: <pointer>: ..." on
// anything unknown, missing, mistyped or under /timing or /context.
Baseline ParseBaseline(const nlohmann::json& doc, const std::string& source);

// "" when every run of b records its inputs; else the one line check warns with: without them,
// a run made from another scenario, model or controller passes on matching numbers.
std::string InputsWarning(const Baseline& b);

// The metrics a new baseline records, and the policy it starts with (documented in the file).
std::vector<std::string> DefaultBaselineMetrics();
nlohmann::json DefaultTolerancesJson();
std::string DefaultBaselineDescription();

// A baseline document for runs: each run's outcome, its inputs (when inputs holds them) and those
// of pointers it holds (a pointer a document lacks, such as /stability/verdict before metrics
// schema 2, is left out), the context of the first run, and tolerances (a "tolerances" object as
// in the file).
nlohmann::json MakeBaseline(const RunSet& runs, const InputSet& inputs,
                            const std::vector<std::string>& pointers,
                            const nlohmann::json& tolerances, const std::string& description);

// What changed between two baselines, one line per run, value or input, for --update.
std::vector<std::string> DiffBaselines(const Baseline& before, const Baseline& after);

// Compares runs against the baseline: per baseline run its inputs (when the baseline records
// them: a run inputs lacks counts as one whose files are all missing), its outcome and every
// metric; a run missing from runs is one failing row. only: shell patterns on run names; when
// not empty, only matching runs of the baseline are considered. Runs the baseline lacks:
// NewRuns.
std::vector<BaselineRow> CompareToBaseline(const Baseline& b, const RunSet& runs,
                                           const InputSet& inputs,
                                           const std::vector<std::string>& only = {});

// The runs (matching only) that none of the baselines holds, as rows of verdict kNew.
std::vector<BaselineRow> NewRuns(const std::vector<Baseline>& baselines, const RunSet& runs,
                                 const std::vector<std::string>& only = {});

}  // namespace fb::gate
