// The sweep summary: one row per task in task-list order — index, id, name, base,
// replicate, axis values, outcome, stable, the chosen metrics — as summary.csv and
// summary.json, the Pareto front of the objectives as pareto.csv. Built only from the task
// list and the result folders, never from timing, so it is byte-identical whatever the
// backend, the worker count or an interruption.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep/task_store.h"

namespace fb {

struct SummaryRowData {
  const SweepTask* task = nullptr;
  std::string outcome;  // completed | diverged | invalid_output | interrupted | crashed | error
                        // | missing
  std::string reason;
  nlohmann::json stable;                // true / false; null when there is no result
  std::vector<nlohmann::json> metrics;  // one per SweepSpec::metrics; null when absent
};

std::vector<SummaryRowData> CollectRows(const SweepFolder& f, const SweepSpec& spec,
                                        const std::vector<SweepTask>& tasks);

// The stability rule applied to one metrics.json (see StabilityRule).
bool IsStable(const StabilityRule& rule, const nlohmann::json& metrics);

// Indices (into rows) of the non-dominated completed rows, ordered by the first objective.
std::vector<size_t> ParetoFront(const SweepSpec& spec, const std::vector<SummaryRowData>& rows);

// Writes summary.csv, summary.json and pareto.csv into the sweep folder.
void WriteSummary(const SweepFolder& f, const SweepSpec& spec,
                  const std::vector<SummaryRowData>& rows);

// The best tasks by the first objective (or the first metric) and the Pareto front.
void PrintBestAndFront(const SweepSpec& spec, const std::vector<SummaryRowData>& rows,
                       std::FILE* out, size_t best = 5);

}  // namespace fb
