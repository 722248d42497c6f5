#include "gate/compare.h"

#include <cmath>

#include "core/text.h"

namespace fb::gate {
namespace {

std::string Label(const std::string& pointer) {
  if (pointer == "/force_true/contact/overshoot_pct") return "overshoot %";
  if (pointer == "/force_true/tracking/rmse_N") return "RMSE N";
  if (pointer == "/force_true/tracking/max_abs_err_N") return "max error N";
  return "`" + pointer + "`";
}

// 4 significant digits: a side-by-side view, not the gate's exact numbers.
std::string Text(const MetricValue& v) {
  return v.kind == MetricValue::kNumber ? NumberText(v.number, 4) : ValueText(v);
}

std::string Cell(const MetricValue& a, const MetricValue& b) {
  std::string s = Text(a) + " / " + Text(b);
  if (a.kind == MetricValue::kNumber && b.kind == MetricValue::kNumber) {
    const double d = a.number - b.number;
    s += " (" + std::string(d > 0 ? "+" : "") + NumberText(d, 3);
    if (b.number != 0)
      s += ", " + std::string(d > 0 ? "+" : "") + NumberText(100.0 * d / std::fabs(b.number), 3) +
           " %";
    s += ")";
  }
  return s;
}

}  // namespace

std::vector<RunPair> PairRuns(const RunSet& a, const RunSet& b, const std::string& prefix_a,
                              const std::string& prefix_b) {
  std::vector<RunPair> out;
  for (const auto& [name, doc] : a) {
    if (name.rfind(prefix_a, 0) != 0) continue;
    const std::string rest = name.substr(prefix_a.size());
    if (b.count(prefix_b + rest)) out.push_back({rest, name, prefix_b + rest});
  }
  return out;  // a is a std::map: sorted by name, hence by key
}

std::vector<std::string> DefaultCompareMetrics() {
  return {"/force_true/contact/overshoot_pct", "/force_true/tracking/rmse_N",
          "/force_true/tracking/max_abs_err_N"};
}

std::string CompareMarkdown(const RunSet& a, const RunSet& b, const std::vector<RunPair>& pairs,
                            const std::vector<std::string>& pointers, const std::string& label_a,
                            const std::string& label_b) {
  std::string m = "| run |";
  std::string rule = "|---|";
  for (const std::string& p : pointers) {
    m += " " + Label(p) + " " + label_a + " / " + label_b + " (Δ, Δ %) |";
    rule += "---|";
  }
  m += "\n" + rule + "\n";
  for (const RunPair& p : pairs) {
    m += "| " + p.key + " |";
    for (const std::string& ptr : pointers)
      m += " " + Cell(Lookup(a.at(p.a), ptr), Lookup(b.at(p.b), ptr)) + " |";
    m += "\n";
  }
  return m;
}

}  // namespace fb::gate
