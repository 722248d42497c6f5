// Two run sets side by side (forcebench compare): runs paired by name, optionally after
// stripping a prefix from each side (results/sim-arm-plane-hi with results/sim-slider-plane-hi
// for prefixes "sim-arm-" and "sim-slider-"), one Markdown row per pair, per metric
// "a / b (Δ, Δ %)".
#pragma once

#include <string>
#include <vector>

#include "gate/results.h"

namespace fb::gate {

struct RunPair {
  std::string key;  // the name without its prefix
  std::string a, b;
};

// Pairs every run of a whose name starts with prefix_a with the run of b named
// prefix_b + the rest; sorted by key. Runs without a partner are left out.
std::vector<RunPair> PairRuns(const RunSet& a, const RunSet& b, const std::string& prefix_a,
                              const std::string& prefix_b);

std::vector<std::string> DefaultCompareMetrics();  // overshoot, RMSE, max error of the true force

// label_a, label_b name the sides in the header.
std::string CompareMarkdown(const RunSet& a, const RunSet& b, const std::vector<RunPair>& pairs,
                            const std::vector<std::string>& pointers, const std::string& label_a,
                            const std::string& label_b);

}  // namespace fb::gate
