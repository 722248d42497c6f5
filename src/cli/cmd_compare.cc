// forcebench compare OLD NEW : two sets of runs side by side, as a Markdown table, with
// Δ = NEW − OLD in % of OLD.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "core/errors.h"
#include "gate/compare.h"
#include "scenario/json_strict.h"

namespace fb {
namespace {

struct CompareArgs {
  std::string old_path, new_path;
  std::vector<std::string> prefixes, metrics;
};

int DoCompare(const CompareArgs& c) {
  const gate::RunSet old_runs = gate::LoadResults({c.old_path}, LoadStrictJsonFile);
  const gate::RunSet new_runs = gate::LoadResults({c.new_path}, LoadStrictJsonFile);
  const std::string po = c.prefixes.empty() ? "" : c.prefixes[0];
  const std::string pn = c.prefixes.empty() ? "" : c.prefixes[1];
  const auto pairs = gate::PairRuns(old_runs, new_runs, po, pn);
  if (pairs.empty())
    throw InputError("compare: no run of " + c.old_path + (po.empty() ? "" : " named " + po + "*") +
                     " has a partner in " + c.new_path + (pn.empty() ? "" : " named " + pn + "*"));
  const std::vector<std::string> metrics =
      c.metrics.empty() ? gate::DefaultCompareMetrics() : c.metrics;
  for (const std::string& m : metrics)
    if (m.empty() || m[0] != '/') throw InputError("--metric " + m + ": expected a JSON pointer");
  const auto [lo, ln] = gate::CompareLabels(c.old_path, c.new_path, po, pn);
  std::fputs(gate::CompareMarkdown(old_runs, new_runs, pairs, metrics, lo, ln).c_str(), stdout);
  return kExitOk;
}

}  // namespace

void AddCompareCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Two sets of runs side by side, OLD then NEW, per run and metric, with Δ = NEW − OLD and "
      "Δ % of OLD");
  cmd->add_option("OLD", args->old_path,
                  "the reference: a run folder or folder of run folders (results/)")
      ->type_name("")
      ->required();
  cmd->add_option("NEW", args->new_path,
                  "the runs compared with it: a run folder or folder of run folders")
      ->type_name("")
      ->required();
  cmd->add_option("--prefix", args->prefixes,
                  "PREFIX_OLD PREFIX_NEW: pair OLD's PREFIX_OLD<rest> with NEW's PREFIX_NEW<rest>")
      ->type_name("PREFIX")
      ->expected(2);
  cmd->add_option("--metric", args->metrics,
                  "JSON pointer into metrics.json (repeatable; default: overshoot, RMSE, max "
                  "error of the true force)")
      ->type_name("POINTER");
  cmd->callback([args, exit_code] { *exit_code = DoCompare(*args); });
}

}  // namespace fb
