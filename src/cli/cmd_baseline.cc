// forcebench baseline RESULTS... -o FILE : record the outcome, inputs and chosen metrics of runs,
// with a tolerance policy, as the reference a later check compares with.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/commands.h"
#include "core/errors.h"
#include "core/patterns.h"
#include "core/text.h"
#include "gate/baseline.h"
#include "scenario/json_strict.h"

namespace fb {
namespace {

struct BaselineArgs {
  std::vector<std::string> results, metrics, only;
  std::string out, description;
  bool update = false;
};

int DoBaseline(const BaselineArgs& a) {
  const bool exists = std::filesystem::exists(a.out);
  if (exists && !a.update)
    throw InputError(a.out + ": exists; pass --update to refresh the baseline on purpose");
  gate::RunSet runs;
  std::map<std::string, std::string> folders;
  std::vector<std::string> names;
  for (auto& [name, doc] : gate::LoadResults(a.results, LoadStrictJsonFile, &folders)) {
    names.push_back(name);
    if (MatchesAny(name, a.only)) runs[name] = doc;
  }
  if (runs.empty())
    throw InputError("baseline: --only: no run matches the given patterns; the runs are: " +
                     NameList(names, 12));
  // What produced each run: a baseline without it could not tell a changed input from a kept one.
  gate::InputSet inputs;
  for (const auto& [name, doc] : runs) {
    std::vector<std::string> missing;
    inputs[name] = gate::ReadRunInputs(folders.at(name), doc, LoadStrictJsonFile, &missing);
    if (!missing.empty())
      throw InputError(folders.at(name) + ": no " + missing.front() +
                       " beside metrics.json; a baseline records what produced each run (the "
                       "folder forcebench run writes holds it)");
  }
  for (const std::string& m : a.metrics) gate::CheckGatedPointer(m, "--metric", m);

  nlohmann::json tolerances = gate::DefaultTolerancesJson();
  std::string description = gate::DefaultBaselineDescription();
  std::vector<std::string> pointers =
      a.metrics.empty() ? gate::DefaultBaselineMetrics() : a.metrics;
  nlohmann::json old_doc;
  gate::Baseline before;
  if (exists) {
    old_doc = LoadStrictJsonFile(a.out);
    before = gate::ParseBaseline(old_doc, a.out);
    tolerances = old_doc["tolerances"];
    description = before.description;
    if (a.metrics.empty()) pointers = before.pointers;
  }
  if (!a.description.empty()) description = a.description;
  nlohmann::json doc = gate::MakeBaseline(runs, inputs, pointers, tolerances, description);
  // With --only, the runs not selected keep their recorded values.
  if (exists && !a.only.empty())
    for (const auto& [name, r] : old_doc["runs"].items())
      if (!doc["runs"].contains(name)) doc["runs"][name] = r;
  const gate::Baseline after = gate::ParseBaseline(doc, a.out);  // checks what is written

  if (exists) {
    const std::vector<std::string> diff = gate::DiffBaselines(before, after);
    for (const std::string& line : diff) std::printf("changed: %s\n", line.c_str());
    std::printf("%s: %zu runs, %zu changes\n", a.out.c_str(), after.runs.size(), diff.size());
  } else {
    std::printf("%s: %zu runs, %zu metrics each\n", a.out.c_str(), after.runs.size(),
                after.runs.empty() ? 0 : after.runs.begin()->second.metrics.size());
  }
  const std::string tmp = a.out + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << doc.dump(2) << "\n";
    if (!out.flush()) throw InputError(a.out + ": cannot write the baseline");
  }
  std::filesystem::rename(tmp, a.out);
  return kExitOk;
}

}  // namespace

void AddBaselineCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<BaselineArgs>();
  CLI::App* cmd = app.add_subcommand(
      "baseline",
      "Record runs' outcomes, metrics and what produced them, with tolerances, as a baseline file");
  cmd->add_option("RESULTS", args->results, "run folders, or folders of them (results/)")
      ->type_name("")
      ->required();
  cmd->add_option("-o,--out", args->out, "the baseline file")->type_name("FILE")->required();
  cmd->add_option("--metric", args->metrics,
                  "JSON pointer to record (repeatable; default: overshoot, peak force, RMSE, max "
                  "error of both forces, mean sigma per window, stability verdict, MuJoCo "
                  "warning count)")
      ->type_name("POINTER");
  cmd->add_option("--only", args->only, "record only runs matching this shell pattern; repeatable")
      ->type_name("PATTERN");
  cmd->add_option("--description", args->description, "the baseline's description")
      ->type_name("TEXT");
  cmd->add_flag("--update", args->update,
                "refresh an existing baseline, keeping its tolerances and metric list, and "
                "record the runs' inputs anew; prints what changed");
  cmd->callback([args, exit_code] { *exit_code = DoBaseline(*args); });
}

}  // namespace fb
