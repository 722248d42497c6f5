// The outputs of a check: the aligned table ending "N passed, N failed", JUnit XML (one test
// case per run × metric and per claim), a Markdown summary and an HTML report, whose images the
// caller places in the report's folder (forcebench check --html DIR).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "gate/verdict.h"

namespace fb::gate {

// only_problems: print only rows that are not a plain pass (the summary lines always).
void PrintTable(const CheckReport& r, std::FILE* out, bool only_problems = false);
// The last line of the table: "N passed, N failed".
std::string SummaryLine(const CheckReport& r);
// "3 expected failures, 1 improved, 2 new runs", or "" when there are none.
std::string DetailLine(const CheckReport& r);
// Its parts: "3 expected failures", "1 improved", ...
std::vector<std::string> DetailParts(const CheckReport& r);

// tests = passed + failed + skipped (xfail and, unless strict, new runs are skipped). A baseline
// row's test case carries its run's wall time; a failure's message is the note, its text the
// numbers; a row that passes but is not a plain pass (improved, XPASS, an allowed input change)
// says so in its system-out.
std::string JUnitXml(const CheckReport& r);
// Starts with a level-1 heading (a page of its own, e.g. $GITHUB_STEP_SUMMARY); markdownlint
// clean under the repository's rules.
std::string Markdown(const CheckReport& r);

// A run the report's rows name (baseline rows, the runs the claims read) and how it fared.
struct CheckedRun {
  std::string run;
  bool failed = false;         // a row naming it fails
  bool input_changed = false;  // made from other inputs than the baseline's
};
// Failed runs first, then runs made from other inputs, then the rest; by name within each.
std::vector<CheckedRun> CheckedRuns(const CheckReport& r);

struct HtmlImage {
  std::string title;
  std::string src;  // path relative to the HTML file, inside its folder
};
std::string Html(const CheckReport& r, const std::vector<HtmlImage>& figures,
                 const std::vector<HtmlImage>& contact_sheets);

}  // namespace fb::gate
