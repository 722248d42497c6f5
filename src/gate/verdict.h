// The rows a check produces and their verdicts: one row per run × metric against a baseline,
// one per claim. Counting and the outputs (gate/report.h) work on these.
#pragma once

#include <string>
#include <vector>

namespace fb::gate {

enum class Verdict {
  kPass,            // within tolerance, or the claim holds
  kImproved,        // beyond tolerance in the better direction: passes, the baseline is stale
  kFail,            // a regression, a missing run or metric, a changed outcome, a broken claim
  kNew,             // a run the baseline does not know: fails only with strict
  kExpectedFail,    // a claim marked expected-to-fail that fails (reported, not counted)
  kUnexpectedPass,  // a claim marked expected-to-fail that holds: passes, the mark is stale
  kInputChanged,    // the run was made from other inputs than the baseline's: fails unless allowed
};
const char* VerdictName(Verdict v);  // pass, improved, FAIL, new, xfail, XPASS, input-changed

struct BaselineRow {
  std::string source;  // the baseline file
  std::string run;
  std::string metric;  // JSON pointer, /outcome/status for the outcome
  std::string baseline, current, delta, delta_pct, allowed;  // as printed
  Verdict verdict = Verdict::kPass;
  std::string note;    // why, for anything but a plain pass
  double time_s = -1;  // the run's wall time (metrics.json /timing/wall_time_s); -1: unknown
};

struct ClaimRow {
  std::string source;  // the claims file
  std::string id;
  std::string section;  // where the claim comes from, e.g. "paper §IV, claim 1"
  std::string text;     // the claim in words
  std::string expr;     // the relation as written
  std::string values;   // the relation with numbers, e.g. "0.32 < 20.85 < 57.48"
  Verdict verdict = Verdict::kPass;
  std::string note;               // the expected-to-fail reason, or what was missing
  std::vector<std::string> runs;  // the runs the relation reads, in order, each once
};

struct Counts {
  int passed = 0, failed = 0, improved = 0, fresh = 0, expected_failures = 0, unexpected_passes = 0,
      input_changed = 0;
};

struct CheckReport {
  std::vector<std::string> baseline_sources, claims_sources;
  std::vector<BaselineRow> baseline;
  std::vector<ClaimRow> claims;
  bool strict = false;              // new runs fail
  bool allow_input_change = false;  // runs whose inputs changed pass (their metrics still count)
  // Whether a row of this verdict fails the check under these rules.
  bool Fails(Verdict v) const;
  Counts Count() const;
  bool Passed() const { return Count().failed == 0; }
};

}  // namespace fb::gate
