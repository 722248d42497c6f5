#include "gate/compare.h"

#include <cmath>
#include <filesystem>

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

std::string SignedShort(double v) { return (v > 0 ? "+" : "") + NumberText(v, 3); }

// Δ = new − old, and Δ % of |old| when old is not 0; empty unless both are numbers.
std::string Delta(const MetricValue& old_v, const MetricValue& new_v) {
  if (old_v.kind != MetricValue::kNumber || new_v.kind != MetricValue::kNumber) return "";
  const double d = new_v.number - old_v.number;
  std::string s = SignedShort(d);
  if (old_v.number != 0) s += " (" + SignedShort(100.0 * d / std::fabs(old_v.number)) + " %)";
  return s;
}

std::string Trimmed(std::string s) {
  while (!s.empty() && (s.back() == '-' || s.back() == '_')) s.pop_back();
  return s;
}

std::string FolderName(const std::string& path) {
  std::filesystem::path p = std::filesystem::path(path).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();  // "results/" is results
  const std::string n = p.filename().string();
  return n.empty() || n == "." ? path : n;
}

}  // namespace

std::vector<RunPair> PairRuns(const RunSet& old_runs, const RunSet& new_runs,
                              const std::string& prefix_old, const std::string& prefix_new) {
  std::vector<RunPair> out;
  for (const auto& [name, doc] : old_runs) {
    if (name.rfind(prefix_old, 0) != 0) continue;
    const std::string rest = name.substr(prefix_old.size());
    if (new_runs.count(prefix_new + rest)) out.push_back({rest, name, prefix_new + rest});
  }
  return out;  // old_runs is a std::map: sorted by name, hence by key
}

std::vector<std::string> DefaultCompareMetrics() {
  return {"/force_true/contact/overshoot_pct", "/force_true/tracking/rmse_N",
          "/force_true/tracking/max_abs_err_N"};
}

std::pair<std::string, std::string> CompareLabels(const std::string& old_path,
                                                  const std::string& new_path,
                                                  const std::string& prefix_old,
                                                  const std::string& prefix_new) {
  const std::string fo = FolderName(old_path), fn = FolderName(new_path);
  if (fo != fn) return {fo, fn};
  const std::string po = Trimmed(prefix_old), pn = Trimmed(prefix_new);
  if (po != pn) return {po.empty() ? fo : po, pn.empty() ? fn : pn};
  if (old_path != new_path) return {old_path, new_path};
  return {"old", "new"};
}

std::string CompareMarkdown(const RunSet& old_runs, const RunSet& new_runs,
                            const std::vector<RunPair>& pairs,
                            const std::vector<std::string>& pointers, const std::string& label_old,
                            const std::string& label_new) {
  std::string m = "| run |";
  std::string rule = "|---|";
  for (const std::string& p : pointers) {
    const std::string l = Label(p);
    m += " " + l + " " + label_old + " | " + l + " " + label_new + " | Δ " + label_new + " − " +
         label_old + " (% of " + label_old + ") |";
    rule += "---|---|---|";
  }
  m += "\n" + rule + "\n";
  for (const RunPair& p : pairs) {
    m += "| " + p.key + " |";
    for (const std::string& ptr : pointers) {
      const MetricValue o = Lookup(old_runs.at(p.old_run), ptr);
      const MetricValue n = Lookup(new_runs.at(p.new_run), ptr);
      m += " " + Text(o) + " | " + Text(n) + " | " + Delta(o, n) + " |";
    }
    m += "\n";
  }
  return m;
}

}  // namespace fb::gate
