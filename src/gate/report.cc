#include "gate/report.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace fb::gate {
namespace {

using Table = std::vector<std::vector<std::string>>;

void PrintAligned(const Table& t, std::FILE* out) {
  std::vector<size_t> w;
  for (const auto& row : t)
    for (size_t i = 0; i < row.size(); ++i) {
      if (w.size() <= i) w.push_back(0);
      w[i] = std::max(w[i], row[i].size());
    }
  for (const auto& row : t) {
    std::string line;
    for (size_t i = 0; i < row.size(); ++i) {
      std::string cell = row[i];
      if (i + 1 < row.size()) cell.resize(w[i], ' ');
      line += (i ? "  " : "") + cell;
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::fprintf(out, "%s\n", line.c_str());
  }
}

std::string Xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// Text in a Markdown table cell: the characters Markdown would read as a cell's end, emphasis,
// code or HTML escaped with a backslash, so that a claim's "<" or "*" stays text.
std::string Md(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|' || c == '\\' || c == '<' || c == '*' || c == '_' || c == '`') o += '\\';
    o += c;
  }
  return o;
}

// Inside a code span only the cell's end needs escaping.
std::string MdCode(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

bool Skipped(Verdict v, bool strict) {
  return v == Verdict::kExpectedFail || (v == Verdict::kNew && !strict);
}

// The numbers of a row, without the note.
std::string BaselineNumbers(const BaselineRow& b) {
  std::string m = b.run + " " + b.metric + ": baseline " + b.baseline + ", current " + b.current;
  if (!b.delta.empty()) m += ", delta " + b.delta + ", allowed " + b.allowed;
  return m;
}

std::string ClaimNumbers(const ClaimRow& c) {
  return c.id + ": " + c.text + ": " + c.expr + " -> " + c.values;
}

const char* CssClass(const CheckReport& r, Verdict v) {
  if (r.Fails(v)) return "fail";
  if (v == Verdict::kPass) return "pass";
  return "other";
}

}  // namespace

std::string SummaryLine(const CheckReport& r) {
  const Counts c = r.Count();
  return std::to_string(c.passed) + " passed, " + std::to_string(c.failed) + " failed";
}

std::vector<std::string> DetailParts(const CheckReport& r) {
  const Counts c = r.Count();
  std::vector<std::string> parts;
  auto add = [&](int n, const char* one, const char* many) {
    if (n > 0) parts.push_back(std::to_string(n) + " " + (n == 1 ? one : many));
  };
  add(c.expected_failures, "expected failure", "expected failures");
  add(c.unexpected_passes, "unexpected pass (expected-to-fail claim holds)",
      "unexpected passes (expected-to-fail claims hold)");
  add(c.improved, "improved beyond tolerance", "improved beyond tolerance");
  add(c.input_changed,
      r.allow_input_change ? "run made from other inputs (allowed)"
                           : "run made from other inputs (fails without --allow-input-change)",
      r.allow_input_change ? "runs made from other inputs (allowed)"
                           : "runs made from other inputs (fail without --allow-input-change)");
  add(c.fresh, r.strict ? "new run (fails with --strict)" : "new run not in the baseline",
      r.strict ? "new runs (fail with --strict)" : "new runs not in the baseline");
  return parts;
}

std::string DetailLine(const CheckReport& r) {
  std::string s;
  for (const std::string& p : DetailParts(r)) s += (s.empty() ? "" : ", ") + p;
  return s;
}

void PrintTable(const CheckReport& r, std::FILE* out, bool only_problems) {
  std::map<std::string, Table> by_source;
  std::vector<std::string> order;
  for (const BaselineRow& b : r.baseline) {
    if (only_problems && b.verdict == Verdict::kPass) continue;
    if (!by_source.count(b.source)) {
      order.push_back(b.source);
      by_source[b.source].push_back({"run", "metric", "baseline", "current", "delta", "delta%",
                                     "allowed", "verdict", "note"});
    }
    by_source[b.source].push_back({b.run, b.metric, b.baseline, b.current, b.delta, b.delta_pct,
                                   b.allowed, VerdictName(b.verdict), b.note});
  }
  for (const std::string& s : order) {
    std::fprintf(out, "baseline %s\n", s.c_str());
    PrintAligned(by_source[s], out);
    std::fprintf(out, "\n");
  }
  by_source.clear();
  order.clear();
  for (const ClaimRow& c : r.claims) {
    if (only_problems && c.verdict == Verdict::kPass) continue;
    if (!by_source.count(c.source)) {
      order.push_back(c.source);
      by_source[c.source].push_back({"claim", "verdict", "values", "statement", "note"});
    }
    by_source[c.source].push_back({c.id, VerdictName(c.verdict), c.values, c.text, c.note});
  }
  for (const std::string& s : order) {
    std::fprintf(out, "claims %s\n", s.c_str());
    PrintAligned(by_source[s], out);
    std::fprintf(out, "\n");
  }
  const std::string detail = DetailLine(r);
  if (!detail.empty()) std::fprintf(out, "%s\n", detail.c_str());
  std::fprintf(out, "%s\n", SummaryLine(r).c_str());
}

std::vector<CheckedRun> CheckedRuns(const CheckReport& r) {
  std::map<std::string, CheckedRun> runs;
  auto mark = [&](const std::string& run, Verdict v) {
    CheckedRun& c = runs[run];
    c.run = run;
    c.failed = c.failed || r.Fails(v);
    c.input_changed = c.input_changed || v == Verdict::kInputChanged;
  };
  for (const BaselineRow& b : r.baseline) mark(b.run, b.verdict);
  for (const ClaimRow& c : r.claims)
    for (const std::string& run : c.runs) mark(run, c.verdict);
  std::vector<CheckedRun> out;
  for (const auto& [name, c] : runs) out.push_back(c);
  auto rank = [](const CheckedRun& c) { return c.failed ? 0 : c.input_changed ? 1 : 2; };
  std::stable_sort(out.begin(), out.end(),
                   [&](const CheckedRun& a, const CheckedRun& b) { return rank(a) < rank(b); });
  return out;
}

std::string JUnitXml(const CheckReport& r) {
  struct Suite {
    int tests = 0, failures = 0, skipped = 0;
    std::map<std::string, double> run_times;  // each run's time counted once in the suite's
    std::string cases;
  };
  std::map<std::string, Suite> suites;
  std::vector<std::string> order;
  auto suite = [&](const std::string& name) -> Suite& {
    if (!suites.count(name)) order.push_back(name);
    return suites[name];
  };
  // why: the failure's message (the note); numbers: its text, so that nothing is written twice.
  auto add = [&](Suite& s, const std::string& cls, const std::string& name, Verdict v,
                 const std::string& why, const std::string& numbers, double time_s) {
    ++s.tests;
    s.cases += "    <testcase classname=\"" + Xml(cls) + "\" name=\"" + Xml(name) + "\"";
    if (time_s >= 0) {
      char t[32];
      std::snprintf(t, sizeof(t), "%.3f", time_s);
      s.cases += std::string(" time=\"") + t + "\"";
      s.run_times[cls] = time_s;
    }
    const std::string message = why.empty() ? numbers : numbers + " (" + why + ")";
    if (r.Fails(v)) {
      ++s.failures;
      s.cases += ">\n      <failure type=\"" + Xml(VerdictName(v)) + "\" message=\"" +
                 Xml(why.empty() ? VerdictName(v) : why) + "\">" + Xml(numbers) +
                 "</failure>\n    </testcase>\n";
    } else if (Skipped(v, r.strict)) {
      ++s.skipped;
      s.cases += ">\n      <skipped message=\"" + Xml(message) + "\"/>\n    </testcase>\n";
    } else if (v != Verdict::kPass) {
      // improved, XPASS, an allowed input change: passes, and says so where a reader looks.
      s.cases += ">\n      <system-out>" + Xml(std::string(VerdictName(v)) + ": " + message) +
                 "</system-out>\n    </testcase>\n";
    } else {
      s.cases += "/>\n";
    }
  };
  for (const BaselineRow& b : r.baseline)
    add(suite("baseline " + b.source), b.run, b.metric, b.verdict, b.note, BaselineNumbers(b),
        b.time_s);
  for (const ClaimRow& c : r.claims)
    add(suite("claims " + c.source), c.source, c.id, c.verdict, c.note, ClaimNumbers(c), -1);
  int tests = 0, failures = 0, skipped = 0;
  for (const auto& [n, s] : suites) {
    tests += s.tests;
    failures += s.failures;
    skipped += s.skipped;
  }
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"forcebench check\" tests=\"" + std::to_string(tests) + "\" failures=\"" +
       std::to_string(failures) + "\" skipped=\"" + std::to_string(skipped) + "\" errors=\"0\">\n";
  for (const std::string& n : order) {
    const Suite& s = suites[n];
    std::string time;
    if (!s.run_times.empty()) {
      double total = 0;
      for (const auto& [run, t] : s.run_times) total += t;
      char t[32];
      std::snprintf(t, sizeof(t), "%.3f", total);
      time = std::string(" time=\"") + t + "\"";
    }
    x += "  <testsuite name=\"" + Xml(n) + "\" tests=\"" + std::to_string(s.tests) +
         "\" failures=\"" + std::to_string(s.failures) + "\" skipped=\"" +
         std::to_string(s.skipped) + "\" errors=\"0\"" + time + ">\n" + s.cases +
         "  </testsuite>\n";
  }
  x += "</testsuites>\n";
  return x;
}

std::string Markdown(const CheckReport& r) {
  const Counts c = r.Count();
  // A level-1 heading first: the page stands alone, e.g. as a CI job's summary.
  std::string m = std::string("# forcebench check: ") + (c.failed ? "FAILED" : "passed") + " — " +
                  SummaryLine(r) + "\n\n";
  const std::vector<std::string> detail = DetailParts(r);
  for (const std::string& d : detail) m += "- " + d + "\n";
  if (!detail.empty()) m += "\n";
  if (!r.claims.empty()) {
    m += "## Claims\n\n| verdict | claim | values | statement | section |\n|---|---|---|---|---|\n";
    for (const ClaimRow& cl : r.claims)
      m += "| " + std::string(VerdictName(cl.verdict)) + " | " + Md(cl.id) + " | `" +
           MdCode(cl.values) + "` | " + Md(cl.text) + (cl.note.empty() ? "" : " — " + Md(cl.note)) +
           " | " + Md(cl.section) + " |\n";
    m += "\n";
  }
  std::string rows;
  int shown = 0;
  for (const BaselineRow& b : r.baseline) {
    if (b.verdict == Verdict::kPass) continue;
    ++shown;
    rows += "| " + std::string(VerdictName(b.verdict)) + " | " + Md(b.run) + " | `" +
            MdCode(b.metric) + "` | " + Md(b.baseline) + " | " + Md(b.current) + " | " +
            Md(b.delta) + " | " + Md(b.delta_pct) + " | " + Md(b.allowed) + " | " + Md(b.note) +
            " |\n";
  }
  m += "## Baseline\n\n";
  const int total = static_cast<int>(r.baseline.size());
  if (shown == 0) {
    m += "All " + std::to_string(total) + " baseline values within tolerance.\n";
  } else {
    m += std::to_string(shown) + " of " + std::to_string(total) +
         " baseline values are not a plain pass:\n\n"
         "| verdict | run | metric | baseline | current | Δ | Δ % | allowed | note |\n"
         "|---|---|---|---|---|---|---|---|---|\n" +
         rows;
  }
  return m;
}

namespace {

// A table's head: one column header per name.
std::string HtmlHead(const std::vector<const char*>& names) {
  std::string h = "<table>\n<thead><tr>";
  for (const char* n : names) h += std::string("<th scope=\"col\">") + n + "</th>";
  return h + "</tr></thead>\n<tbody>\n";
}

std::string HtmlBaselineRows(const CheckReport& r, const std::vector<const BaselineRow*>& rows) {
  std::string h =
      HtmlHead({"verdict", "run", "metric", "baseline", "current", "Δ", "Δ %", "allowed", "note"});
  for (const BaselineRow* b : rows)
    h += std::string("<tr class=\"") + CssClass(r, b->verdict) + "\"><td class=\"v\">" +
         VerdictName(b->verdict) + "</td><td class=\"run\">" + Xml(b->run) + "</td><td><code>" +
         Xml(b->metric) + "</code></td><td class=\"num\">" + Xml(b->baseline) +
         "</td><td class=\"num\">" + Xml(b->current) + "</td><td class=\"num\">" + Xml(b->delta) +
         "</td><td class=\"num\">" + Xml(b->delta_pct) + "</td><td class=\"num\">" +
         Xml(b->allowed) + "</td><td>" + Xml(b->note) + "</td></tr>\n";
  return h + "</tbody>\n</table>\n";
}

std::string HtmlClaimRows(const CheckReport& r, const std::vector<const ClaimRow*>& rows) {
  std::string h = HtmlHead({"verdict", "claim", "statement", "values", "section", "note"});
  for (const ClaimRow* c : rows)
    h += std::string("<tr class=\"") + CssClass(r, c->verdict) + "\"><td class=\"v\">" +
         VerdictName(c->verdict) + "</td><td class=\"id\"><code>" + Xml(c->id) +
         "</code></td><td>" + Xml(c->text) + "</td><td class=\"values\"><code>" + Xml(c->values) +
         "</code></td><td>" + Xml(c->section) + "</td><td>" + Xml(c->note) + "</td></tr>\n";
  return h + "</tbody>\n</table>\n";
}

std::string HtmlImages(const std::vector<HtmlImage>& images) {
  std::string h;
  for (const HtmlImage& f : images)
    h += "<figure><img src=\"" + Xml(f.src) + "\" alt=\"" + Xml(f.title) + "\"><figcaption>" +
         Xml(f.title) + "</figcaption></figure>\n";
  return h;
}

}  // namespace

std::string Html(const CheckReport& r, const std::vector<HtmlImage>& figures,
                 const std::vector<HtmlImage>& contact_sheets) {
  const Counts c = r.Count();
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<title>forcebench check</title>\n<style>\n"
      "body{font-family:system-ui,sans-serif;margin:24px;color:#222;max-width:1400px}\n"
      "h1{font-size:22px}h2{font-size:18px;margin-top:28px}\n"
      ".verdict{font-size:20px;padding:10px 14px;border-radius:6px;display:inline-block}\n"
      ".ok{background:#e3f4e3;color:#185c18}.bad{background:#fbe3e3;color:#8a1616}\n"
      "table{border-collapse:collapse;font-size:13px;margin:8px 0}\n"
      "th,td{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}\n"
      "th{background:#f0f0f0}td.num{text-align:right;font-family:monospace}\n"
      "td.num,td.run,td.id,td.values{white-space:nowrap}\n"
      "code{font-size:12px}summary{cursor:pointer;font-size:15px;margin:6px 0}\n"
      "tr.fail td{background:#fbe3e3}tr.other td{background:#fff6d9}\n"
      ".v{font-weight:bold}tr.pass .v{color:#185c18}tr.fail .v{color:#8a1616}\n"
      "figure{display:inline-block;margin:8px}figure img{width:580px;border:1px solid "
      "#ddd}figcaption{font-size:12px;color:#555}\n"
      "</style></head><body>\n<h1>forcebench check</h1>\n";
  h += std::string("<p class=\"verdict ") + (c.failed ? "bad" : "ok") + "\">" +
       (c.failed ? "FAILED: " : "passed: ") + Xml(SummaryLine(r)) + "</p>\n";
  const std::string detail = DetailLine(r);
  if (!detail.empty()) h += "<p>" + Xml(detail) + ".</p>\n";
  h += "<p>Baselines: ";
  for (const std::string& s : r.baseline_sources) h += "<code>" + Xml(s) + "</code> ";
  h += "<br>Claims: ";
  for (const std::string& s : r.claims_sources) h += "<code>" + Xml(s) + "</code> ";
  h += "</p>\n";

  // What needs a reviewer's attention first: failures, changed inputs, then improvements, new
  // runs, XPASS.
  std::vector<const BaselineRow*> attention_b;
  std::vector<const ClaimRow*> attention_c;
  for (const BaselineRow& b : r.baseline)
    if (b.verdict != Verdict::kPass) attention_b.push_back(&b);
  std::stable_sort(
      attention_b.begin(), attention_b.end(), [&](const BaselineRow* a, const BaselineRow* b) {
        auto rank = [&](const BaselineRow* x) {
          return r.Fails(x->verdict) ? 0 : x->verdict == Verdict::kInputChanged ? 1 : 2;
        };
        return rank(a) < rank(b);
      });
  for (const ClaimRow& cl : r.claims)
    if (cl.verdict == Verdict::kFail || cl.verdict == Verdict::kUnexpectedPass)
      attention_c.push_back(&cl);
  if (!attention_b.empty() || !attention_c.empty()) {
    h += "<h2>Needs attention</h2>\n";
    if (!attention_c.empty()) h += HtmlClaimRows(r, attention_c);
    if (!attention_b.empty()) h += HtmlBaselineRows(r, attention_b);
  }

  if (!figures.empty()) h += "<h2>Force and σ</h2>\n" + HtmlImages(figures);
  if (!contact_sheets.empty())
    h += "<h2>Contact sheets of the checked runs</h2>\n<p>Failed runs first, then runs made from "
         "other inputs.</p>\n" +
         HtmlImages(contact_sheets);
  for (const std::string& src : r.claims_sources) {
    std::vector<const ClaimRow*> rows;
    for (const ClaimRow& cl : r.claims)
      if (cl.source == src) rows.push_back(&cl);
    h += "<h2>Claims <code>" + Xml(src) + "</code> (" + std::to_string(rows.size()) + ")</h2>\n" +
         HtmlClaimRows(r, rows);
  }
  std::vector<std::string> sources = r.baseline_sources;
  for (const BaselineRow& b : r.baseline)
    if (std::find(sources.begin(), sources.end(), b.source) == sources.end())
      sources.push_back(b.source);
  for (const std::string& src : sources) {
    std::vector<const BaselineRow*> rows;
    int failed = 0;
    for (const BaselineRow& b : r.baseline)
      if (b.source == src) {
        rows.push_back(&b);
        failed += r.Fails(b.verdict);
      }
    if (rows.empty()) continue;
    h += "<h2>Baseline <code>" + Xml(src) +
         "</code></h2>\n<details><summary>every run × metric: " + std::to_string(rows.size()) +
         " rows, " + std::to_string(failed) + " failed</summary>\n" + HtmlBaselineRows(r, rows) +
         "</details>\n";
  }
  h += "</body></html>\n";
  return h;
}

}  // namespace fb::gate
