#include "cli/summary.h"

#include <cmath>
#include <string>
#include <vector>

#include "control/ahi.h"

namespace fb {
namespace {

double Get(const nlohmann::ordered_json& j, const std::vector<std::string>& path) {
  const nlohmann::ordered_json* p = &j;
  for (const std::string& k : path) {
    if (!p->is_object() || !p->contains(k)) return NAN;
    p = &(*p)[k];
  }
  return p->is_number() ? p->get<double>() : NAN;
}

std::string Label(const Scenario& s) {
  const std::string& t = s.controller.type;
  if (t == "ahi") {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "ahi(%g)", s.controller.As<AhiParams>().sigma);
    return buf;
  }
  if (!s.controller.mode.empty()) return t + "(" + s.controller.mode + ")";
  return t;
}

}  // namespace

SummaryRow SummaryRowFrom(const Scenario& s, const nlohmann::ordered_json& m) {
  SummaryRow r;
  r.name = s.name;
  r.controller = Label(s);
  r.outcome = m["outcome"]["status"].get<std::string>();
  r.stability = m["stability"]["verdict"].get<std::string>();
  r.overshoot_pct = Get(m, {"force_true", "contact", "overshoot_pct"});
  r.rise_time_s = Get(m, {"force_true", "contact", "rise_time_s"});
  r.rmse_N = Get(m, {"force_true", "tracking", "rmse_N"});
  r.max_abs_err_N = Get(m, {"force_true", "tracking", "max_abs_err_N"});
  r.sigma_approach_mean = Get(m, {"telemetry", "sigma", "approach", "mean"});
  r.sigma_tracking_mean = Get(m, {"telemetry", "sigma", "tracking", "mean"});
  return r;
}

namespace {

// One column of the table and of summary.csv: a text or a number of the row.
struct Column {
  const char* heading;  // in the table
  const char* key;      // in summary.csv
  int width;            // in the table
  std::string SummaryRow::*text;
  double SummaryRow::*number;
  int precision;  // of a number in the table
  bool dash;      // a number that does not exist is "-" in the table (else printed as is)
};

const std::vector<Column>& Columns() {
  static const std::vector<Column> kColumns = {
      {"run", "run", 32, &SummaryRow::name, nullptr, 0, false},
      {"controller", "controller", 14, &SummaryRow::controller, nullptr, 0, false},
      {"outcome", "outcome", 10, &SummaryRow::outcome, nullptr, 0, false},
      {"stability", "stability", 12, &SummaryRow::stability, nullptr, 0, false},
      {"overshoot%", "overshoot_pct", 10, nullptr, &SummaryRow::overshoot_pct, 2, false},
      {"rise_s", "rise_time_s", 8, nullptr, &SummaryRow::rise_time_s, 3, false},
      {"rmse_N", "rmse_N", 9, nullptr, &SummaryRow::rmse_N, 4, false},
      {"maxerr_N", "max_abs_err_N", 9, nullptr, &SummaryRow::max_abs_err_N, 4, false},
      // A controller without a σ (PI, most plugins) shows "-" there.
      {"sig_appr", "sigma_approach_mean", 9, nullptr, &SummaryRow::sigma_approach_mean, 5, true},
      {"sig_track", "sigma_tracking_mean", 9, nullptr, &SummaryRow::sigma_tracking_mean, 5, true},
  };
  return kColumns;
}

// A CSV field: quoted when it holds a separator, a quote or a line break.
std::string CsvText(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void PrintSummary(const std::vector<SummaryRow>& rows, std::FILE* out) {
  const std::vector<Column>& cols = Columns();
  for (std::size_t i = 0; i < cols.size(); ++i)
    std::fprintf(out, cols[i].text ? "%s%-*s" : "%s%*s", i ? " " : "", cols[i].width,
                 cols[i].heading);
  std::fprintf(out, "\n");
  for (const SummaryRow& r : rows) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const Column& c = cols[i];
      const char* sep = i ? " " : "";
      if (c.text)
        std::fprintf(out, "%s%-*s", sep, c.width, (r.*c.text).c_str());
      else if (c.dash && std::isnan(r.*c.number))
        std::fprintf(out, "%s%*s", sep, c.width, "-");
      else
        std::fprintf(out, "%s%*.*f", sep, c.width, c.precision, r.*c.number);
    }
    std::fprintf(out, "\n");
  }
}

std::string SummaryCsv(const std::vector<SummaryRow>& rows) {
  const std::vector<Column>& cols = Columns();
  std::string csv;
  for (std::size_t i = 0; i < cols.size(); ++i) csv += std::string(i ? "," : "") + cols[i].key;
  csv += "\n";
  for (const SummaryRow& r : rows) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const Column& c = cols[i];
      if (i) csv += ",";
      if (c.text) {
        csv += CsvText(r.*c.text);
      } else if (!std::isnan(r.*c.number)) {
        char buf[40];
        std::snprintf(buf, sizeof(buf), "%.10g", r.*c.number);
        csv += buf;
      }
    }
    csv += "\n";
  }
  return csv;
}

}  // namespace fb
