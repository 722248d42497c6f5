// Two run sets side by side (forcebench compare OLD NEW): runs paired by name, optionally after
// stripping a prefix from each side (results/sim-slider-plane-hi with results/sim-arm-plane-hi
// for prefixes "sim-slider-" and "sim-arm-"), one Markdown row per pair, per metric the old and
// the new value and Δ = new − old with Δ % of |old|.
#pragma once

#include <string>
#include <vector>

#include "gate/results.h"

namespace fb::gate {

struct RunPair {
  std::string key;  // the name without its prefix
  std::string old_run, new_run;
};

// Pairs every run of old_runs whose name starts with prefix_old with the run of new_runs named
// prefix_new + the rest; sorted by key. Runs without a partner are left out.
std::vector<RunPair> PairRuns(const RunSet& old_runs, const RunSet& new_runs,
                              const std::string& prefix_old, const std::string& prefix_new);

std::vector<std::string> DefaultCompareMetrics();  // overshoot, RMSE, max error of the true force

// The column labels of the two sides: the folders' names; when those are the same, the prefixes
// without their trailing - or _ (when they differ), else the paths as given, else "old" and "new".
std::pair<std::string, std::string> CompareLabels(const std::string& old_path,
                                                  const std::string& new_path,
                                                  const std::string& prefix_old,
                                                  const std::string& prefix_new);

// label_old, label_new name the sides in the header, which states Δ's direction.
std::string CompareMarkdown(const RunSet& old_runs, const RunSet& new_runs,
                            const std::vector<RunPair>& pairs,
                            const std::vector<std::string>& pointers, const std::string& label_old,
                            const std::string& label_new);

}  // namespace fb::gate
