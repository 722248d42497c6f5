// Metrics documents of a set of runs, the input of the regression gate. A document is the
// content of one results/<run>/metrics.json (schema_version 1 to 3), whether read from a
// result folder or taken from an in-memory run (fb::RunResult::metrics).
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fb::gate {

// Run name -> its metrics document.
using RunSet = std::map<std::string, nlohmann::json>;

// Reads one JSON file; throws InputError naming the file (e.g. fb::LoadStrictJsonFile).
using JsonLoader = std::function<nlohmann::json(const std::string& path)>;

// Loads run folders: each path is either a run folder (it holds metrics.json) or a folder of
// run folders (results/), whose sub-folders without metrics.json (incomplete runs) are skipped.
// The run's name is the document's /name. Throws InputError for a path that is neither, a
// metrics.json whose schema_version is not 1, 2 or 3, or two runs of the same name. folders, when
// given, receives each run's folder.
RunSet LoadResults(const std::vector<std::string>& paths, const JsonLoader& load,
                   std::map<std::string, std::string>* folders = nullptr);

// Adds one document (checked as LoadResults does); source names it in errors.
void AddRun(RunSet& runs, const nlohmann::json& metrics, const std::string& source);

// One value inside a metrics document.
struct MetricValue {
  enum Kind { kMissing, kNull, kNumber, kString, kOther } kind = kMissing;
  double number = 0.0;
  std::string text;  // kString: the string; kOther: its JSON
};
MetricValue Lookup(const nlohmann::json& doc, const std::string& pointer);
// "0.3214", "null", "missing", "\"completed\"" for tables and messages.
std::string ValueText(const MetricValue& v);

// True for pointers the gate never compares: /timing and /context (machine- and load-
// dependent: wall time, steps per second, frame timing; versions and revision).
bool IsUngatedPointer(const std::string& pointer);
// Throws InputError "<source>: <where>: ..." unless pointer is a valid JSON pointer that the
// gate may compare.
void CheckGatedPointer(const std::string& pointer, const std::string& source,
                       const std::string& where);

}  // namespace fb::gate
