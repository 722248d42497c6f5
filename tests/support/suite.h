// Running scenario files in-process for tests: load with overrides and patterns, run without
// writing, and look up metrics by JSON pointer.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gate/claims.h"
#include "runner/run.h"
#include "runner/schema.h"
#include "scenario/scenario.h"

namespace fb::test {

// Loads path (relative to the source tree) with "--set"-style overrides and run patterns.
std::vector<Scenario> Load(const std::string& path, const std::vector<std::string>& sets = {},
                           const std::vector<std::string>& only = {});

// Runs every scenario in memory (write = false); keyed by run name. Each run's MuJoCo
// warnings fail the calling test (ExpectNoWarnings).
std::map<std::string, RunResult> RunAll(const std::vector<Scenario>& scenarios);

// A number inside metrics.json by JSON pointer, e.g. "/force_true/contact/overshoot_pct".
double Metric(const RunResult& r, const std::string& pointer);

// The timestep check: each run of coarse against its namesake in fine (printing both):
// the true force's overshoot within overshoot_pp percentage points and its tracking RMSE within
// rmse_rel × the coarse RMSE + rmse_abs_N.
void ExpectSameHeadlineMetrics(const std::map<std::string, RunResult>& coarse,
                               const std::map<std::string, RunResult>& fine, double overshoot_pp,
                               double rmse_rel, double rmse_abs_N);

// The MuJoCo warnings metrics.json reports for the run (/mujoco_warnings/count, metrics schema
// 2), or 0 when the document has no such block.
int MujocoWarningCount(const RunResult& r);

// The metrics of in-memory runs, as the regression gate reads them.
gate::RunSet ToRunSet(const std::map<std::string, RunResult>& runs);

// Evaluates a claims file (relative to the source tree) on runs and prints the claims table.
// Adds a test failure for every claim not marked expected-to-fail that fails, and for every
// expected-to-fail claim that holds (its mark is stale); returns the rows.
std::vector<gate::ClaimRow> ExpectClaimsHold(const std::string& claims_file,
                                             const gate::RunSet& runs);

}  // namespace fb::test
