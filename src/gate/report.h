// The outputs of a check: the aligned table ending "N passed, N failed", JUnit XML (one test
// case per run × metric and per claim), a Markdown summary and a self-contained HTML report.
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

// tests = passed + failed + skipped (xfail and, unless strict, new runs are skipped).
std::string JUnitXml(const CheckReport& r);
std::string Markdown(const CheckReport& r);

struct HtmlImage {
  std::string title;
  std::string src;  // path relative to the HTML file
};
std::string Html(const CheckReport& r, const std::vector<HtmlImage>& figures,
                 const std::vector<HtmlImage>& contact_sheets);

}  // namespace fb::gate
