// Running scenario files in-process for tests: load with overrides and patterns, run without
// writing, and look up metrics by JSON pointer.
#pragma once

#include <map>
#include <string>
#include <vector>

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

}  // namespace fb::test
