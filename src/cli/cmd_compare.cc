// forcebench compare A B : two sets of runs side by side, as a Markdown table.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "core/errors.h"
#include "gate/compare.h"
#include "scenario/json_strict.h"

namespace fb {
namespace {

struct CompareArgs {
  std::string a, b;
  std::vector<std::string> prefixes, metrics;
};

std::string Trimmed(std::string s) {
  while (!s.empty() && (s.back() == '-' || s.back() == '_')) s.pop_back();
  return s;
}

int DoCompare(const CompareArgs& c) {
  const gate::RunSet a = gate::LoadResults({c.a}, LoadStrictJsonFile);
  const gate::RunSet b = gate::LoadResults({c.b}, LoadStrictJsonFile);
  const std::string pa = c.prefixes.empty() ? "" : c.prefixes[0];
  const std::string pb = c.prefixes.empty() ? "" : c.prefixes[1];
  const auto pairs = gate::PairRuns(a, b, pa, pb);
  if (pairs.empty())
    throw InputError("compare: no run of " + c.a + (pa.empty() ? "" : " named " + pa + "*") +
                     " has a partner in " + c.b + (pb.empty() ? "" : " named " + pb + "*"));
  const std::vector<std::string> metrics =
      c.metrics.empty() ? gate::DefaultCompareMetrics() : c.metrics;
  for (const std::string& m : metrics)
    if (m.empty() || m[0] != '/') throw InputError("--metric " + m + ": expected a JSON pointer");
  const std::string la = pa.empty() ? "A" : Trimmed(pa), lb = pb.empty() ? "B" : Trimmed(pb);
  std::fputs(gate::CompareMarkdown(a, b, pairs, metrics, la, lb).c_str(), stdout);
  return kExitOk;
}

}  // namespace

void AddCompareCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Two sets of runs side by side per run and metric, with delta and delta %");
  cmd->add_option("A", args->a, "run folder or folder of run folders")->type_name("")->required();
  cmd->add_option("B", args->b, "run folder or folder of run folders")->type_name("")->required();
  cmd->add_option("--prefix", args->prefixes,
                  "PREFIX_A PREFIX_B: pair A's PREFIX_A<rest> with B's PREFIX_B<rest>")
      ->type_name("PREFIX")
      ->expected(2);
  cmd->add_option("--metric", args->metrics,
                  "JSON pointer into metrics.json (repeatable; default: overshoot, RMSE, max "
                  "error of the true force)")
      ->type_name("POINTER");
  cmd->callback([args, exit_code] { *exit_code = DoCompare(*args); });
}

}  // namespace fb
