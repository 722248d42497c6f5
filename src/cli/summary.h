// The summary of runs: one row per run, its outcome and stability verdict, headline metrics of
// the true force and the mean σ during the approach and the tracking window; printed as the
// table after runs and written as summary.csv, both from one list of columns.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace fb {

struct SummaryRow {
  std::string name, controller, outcome, stability;
  double overshoot_pct, rise_time_s, rmse_N, max_abs_err_N, sigma_approach_mean,
      sigma_tracking_mean;
};

SummaryRow SummaryRowFrom(const Scenario& s, const nlohmann::ordered_json& metrics);
void PrintSummary(const std::vector<SummaryRow>& rows, std::FILE* out);
// The same rows as CSV: a header of the columns' names (with units) and one line per row; a
// value that does not exist is empty.
std::string SummaryCsv(const std::vector<SummaryRow>& rows);

}  // namespace fb
