#include "sweep/summary.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/file_text.h"
#include "record/result_folder.h"
#include "sweep/pool.h"

namespace fb {
namespace {

using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

std::string Cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) {
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.10g", v.get<double>());
    return buf;
  }
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  return v.dump();
}

const json* At(const json& doc, const std::string& ptr) {
  const json::json_pointer p(ptr);
  return doc.contains(p) ? &doc.at(p) : nullptr;
}

bool ObjectivesOk(const SweepSpec& spec, const SummaryRowData& r, std::vector<double>& v) {
  if (r.outcome != "completed") return false;
  v.clear();
  for (const Objective& o : spec.objectives) {
    for (size_t m = 0; m < spec.metrics.size(); ++m)
      if (spec.metrics[m].name == o.metric) {
        if (!r.metrics[m].is_number()) return false;
        v.push_back(o.minimise ? r.metrics[m].get<double>() : -r.metrics[m].get<double>());
      }
  }
  return true;
}

std::string Header(const SweepSpec& spec) {
  std::string h = "index,id,name,base,replicate";
  for (const Axis& a : spec.axes) h += "," + a.name;
  h += ",outcome,stable";
  for (const SweepMetric& m : spec.metrics) h += "," + m.name;
  return h + "\n";
}

std::string CsvLine(const SweepSpec& spec, const SummaryRowData& r) {
  const SweepTask& t = *r.task;
  std::string l = std::to_string(t.index) + "," + t.id + "," + t.name + "," + t.base + "," +
                  std::to_string(t.replicate);
  for (const Axis& a : spec.axes) l += "," + Cell(json::parse(t.axes.at(a.name).dump()));
  l += "," + r.outcome + "," + Cell(r.stable);
  for (const json& m : r.metrics) l += "," + Cell(m);
  return l + "\n";
}

}  // namespace

bool IsStable(const StabilityRule& rule, const json& m) {
  if (!rule.pointer.empty()) {
    const json* v = At(m, rule.pointer);
    if (v == nullptr || !v->is_string()) return false;
    return std::find(rule.stable_values.begin(), rule.stable_values.end(), v->get<std::string>()) !=
           rule.stable_values.end();
  }
  const json* status = At(m, "/outcome/status");
  const json* err = At(m, "/force_true/tracking/max_abs_err_N");
  const json* losses = At(m, "/force_true/contact_losses/count");
  return status != nullptr && *status == "completed" && err != nullptr && err->is_number() &&
         err->get<double>() <= rule.max_abs_err_N &&
         (rule.max_contact_losses < 0 ||
          (losses != nullptr && losses->get<int>() <= rule.max_contact_losses));
}

std::vector<SummaryRowData> CollectRows(const SweepFolder& f, const SweepSpec& spec,
                                        const std::vector<SweepTask>& tasks) {
  std::vector<SummaryRowData> rows;
  for (const SweepTask& t : tasks) {
    SummaryRowData r;
    r.task = &t;
    r.metrics.assign(spec.metrics.size(), json());
    const std::string dir = f.TaskDir(t);
    // A folder left by another task (an edited sweep) does not count: task.json names the id.
    const bool ours = TaskComplete(f, t, "");
    if (ours) {
      try {
        const json m = json::parse(FileText(dir + "/metrics.json"));
        r.outcome = m.at("/outcome/status"_json_pointer).get<std::string>();
        r.reason = m.at("/outcome/reason"_json_pointer).get<std::string>();
        r.stable = IsStable(spec.stability, m);
        for (size_t i = 0; i < spec.metrics.size(); ++i)
          if (const json* v = At(m, spec.metrics[i].pointer)) r.metrics[i] = *v;
      } catch (const std::exception& e) {
        r.outcome = "damaged";
        r.reason = e.what();
      }
    } else if (std::filesystem::exists(dir + "/failure.json")) {
      try {
        const json j = json::parse(FileText(dir + "/failure.json"));
        if (j.at("id") == t.id) {
          r.outcome = j.at("outcome").get<std::string>();
          r.reason = j.at("reason").get<std::string>();
        } else {
          r.outcome = "missing";
        }
      } catch (const std::exception& e) {
        r.outcome = "damaged";
        r.reason = e.what();
      }
    } else {
      r.outcome = "missing";
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<size_t> ParetoFront(const SweepSpec& spec, const std::vector<SummaryRowData>& rows) {
  std::vector<size_t> front;
  if (spec.objectives.empty()) return front;
  std::vector<std::vector<double>> v(rows.size());
  std::vector<bool> ok(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) ok[i] = ObjectivesOk(spec, rows[i], v[i]);
  for (size_t i = 0; i < rows.size(); ++i) {
    if (!ok[i]) continue;
    bool dominated = false;
    for (size_t j = 0; j < rows.size() && !dominated; ++j) {
      if (!ok[j] || j == i) continue;
      bool no_worse = true, better = false;
      for (size_t k = 0; k < v[i].size(); ++k) {
        if (v[j][k] > v[i][k]) no_worse = false;
        if (v[j][k] < v[i][k]) better = true;
      }
      // Equal points: the first in task order stays on the front.
      dominated = no_worse && (better || j < i);
    }
    if (!dominated) front.push_back(i);
  }
  std::stable_sort(front.begin(), front.end(),
                   [&](size_t a, size_t b) { return v[a][0] < v[b][0]; });
  return front;
}

void WriteSummary(const SweepFolder& f, const SweepSpec& spec,
                  const std::vector<SummaryRowData>& rows) {
  std::string csv = Header(spec);
  ordered_json js;
  js["sweep"] = spec.name;
  js["axes"] = ordered_json::array();
  for (const Axis& a : spec.axes) js["axes"].push_back({{"name", a.name}, {"pointer", a.pointer}});
  js["metrics"] = ordered_json::array();
  for (const SweepMetric& m : spec.metrics)
    js["metrics"].push_back({{"name", m.name}, {"pointer", m.pointer}});
  js["objectives"] = ordered_json::array();
  for (const Objective& o : spec.objectives)
    js["objectives"].push_back({{"metric", o.metric}, {"goal", o.minimise ? "min" : "max"}});
  js["tasks"] = ordered_json::array();
  for (const SummaryRowData& r : rows) {
    csv += CsvLine(spec, r);
    ordered_json row;
    row["index"] = r.task->index;
    row["id"] = r.task->id;
    row["name"] = r.task->name;
    row["base"] = r.task->base;
    row["replicate"] = r.task->replicate;
    row["axes"] = r.task->axes;
    row["outcome"] = r.outcome;
    row["reason"] = r.reason;
    row["stable"] = r.stable;
    ordered_json m;
    for (size_t i = 0; i < spec.metrics.size(); ++i) m[spec.metrics[i].name] = r.metrics[i];
    row["metrics"] = m;
    js["tasks"].push_back(row);
  }
  std::string pareto = Header(spec);
  for (size_t i : ParetoFront(spec, rows)) pareto += CsvLine(spec, rows[i]);
  WriteFileAtomic(f.Path("summary.json"), js.dump(2) + "\n");
  WriteFileAtomic(f.Path("pareto.csv"), pareto);
  WriteFileAtomic(f.Path("summary.csv"), csv);
}

void PrintBestAndFront(const SweepSpec& spec, const std::vector<SummaryRowData>& rows,
                       std::FILE* out, size_t best) {
  std::map<std::string, int> counts;
  for (const SummaryRowData& r : rows) ++counts[r.outcome];
  std::fprintf(out, "%zu tasks:", rows.size());
  for (const auto& [k, n] : counts) std::fprintf(out, " %d %s", n, k.c_str());
  std::fprintf(out, "\n");
  if (spec.metrics.empty()) return;
  size_t key = 0;
  bool minimise = true;
  if (!spec.objectives.empty())
    for (size_t m = 0; m < spec.metrics.size(); ++m)
      if (spec.metrics[m].name == spec.objectives[0].metric) {
        key = m;
        minimise = spec.objectives[0].minimise;
      }
  auto table = [&](const char* title, const std::vector<size_t>& idx) {
    std::fprintf(out, "\n%s\n%-56s %-10s", title, "task", "outcome");
    for (const SweepMetric& m : spec.metrics) std::fprintf(out, " %14s", m.name.c_str());
    std::fprintf(out, "\n");
    for (size_t i : idx) {
      std::fprintf(out, "%-56s %-10s", rows[i].task->name.c_str(), rows[i].outcome.c_str());
      for (const json& v : rows[i].metrics) std::fprintf(out, " %14s", Cell(v).c_str());
      std::fprintf(out, "\n");
    }
  };
  std::vector<size_t> order;
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i].outcome == "completed" && rows[i].metrics[key].is_number()) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const double x = rows[a].metrics[key].get<double>(), y = rows[b].metrics[key].get<double>();
    return minimise ? x < y : x > y;
  });
  if (order.size() > best) order.resize(best);
  table(("best by " + spec.metrics[key].name + ":").c_str(), order);
  if (!spec.objectives.empty()) {
    std::string t = "Pareto front (";
    for (size_t i = 0; i < spec.objectives.size(); ++i)
      t += (i ? ", " : "") + std::string(spec.objectives[i].minimise ? "min " : "max ") +
           spec.objectives[i].metric;
    table((t + "):").c_str(), ParetoFront(spec, rows));
  }
}

}  // namespace fb
