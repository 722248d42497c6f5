// forcebench check RESULTS... --baseline FILE [--claims FILE]... : the CI regression gate.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/commands.h"
#include "core/errors.h"
#include "gate/baseline.h"
#include "gate/claims.h"
#include "gate/report.h"
#include "scenario/json_strict.h"

namespace fb {
namespace {
namespace fs = std::filesystem;

struct CheckArgs {
  std::vector<std::string> results, baselines, claims, only, figures;
  std::string junit, markdown, html;
  bool strict = false, brief = false;
};

void WriteText(const std::string& path, const std::string& text) {
  const fs::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
  }
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw InputError(path + ": cannot write the report");
}

// src relative to the folder of the HTML file, so the report folder can be moved whole.
std::string RelativeTo(const std::string& src, const std::string& html) {
  const fs::path dir = fs::absolute(fs::path(html)).parent_path();
  return fs::absolute(src).lexically_normal().lexically_relative(dir.lexically_normal()).string();
}

int DoCheck(const CheckArgs& a) {
  if (a.baselines.empty() && a.claims.empty())
    throw InputError("check: give a --baseline FILE, a --claims FILE or both");
  std::map<std::string, std::string> folders;
  const gate::RunSet runs = gate::LoadResults(a.results, LoadStrictJsonFile, &folders);
  gate::CheckReport report;
  report.strict = a.strict;
  std::vector<gate::Baseline> baselines;
  for (const std::string& f : a.baselines) {
    baselines.push_back(gate::ParseBaseline(LoadStrictJsonFile(f), f));
    report.baseline_sources.push_back(f);
  }
  std::vector<gate::Claims> claims;
  for (const std::string& f : a.claims) {
    claims.push_back(gate::ParseClaims(LoadStrictJsonFile(f), f));
    report.claims_sources.push_back(f);
  }
  for (const gate::Baseline& b : baselines) {
    const auto rows = gate::CompareToBaseline(b, runs, a.only);
    report.baseline.insert(report.baseline.end(), rows.begin(), rows.end());
  }
  if (!baselines.empty()) {
    const auto rows = gate::NewRuns(baselines, runs, a.only);
    report.baseline.insert(report.baseline.end(), rows.begin(), rows.end());
  }
  for (const gate::Claims& c : claims) {
    const auto rows = gate::EvaluateClaims(c, runs);
    report.claims.insert(report.claims.end(), rows.begin(), rows.end());
  }
  gate::PrintTable(report, stdout, a.brief);
  if (!a.junit.empty()) WriteText(a.junit, gate::JUnitXml(report));
  if (!a.markdown.empty()) WriteText(a.markdown, gate::Markdown(report));
  if (!a.html.empty()) {
    std::vector<gate::HtmlImage> figures, sheets;
    for (const std::string& f : a.figures) {
      if (!fs::is_regular_file(f)) throw InputError("--figure " + f + ": no such file");
      figures.push_back({fs::path(f).stem().string(), RelativeTo(f, a.html)});
    }
    for (const auto& [run, dir] : folders) {
      // The key frames' sheet, else that of the full frame sequence.
      for (const fs::path& sheet :
           {fs::path(dir) / "contact_sheet.png", fs::path(dir) / "frames" / "contact_sheet.png"})
        if (fs::is_regular_file(sheet)) {
          sheets.push_back({run, RelativeTo(sheet.string(), a.html)});
          break;
        }
    }
    WriteText(a.html, gate::Html(report, figures, sheets));
  }
  return report.Passed() ? kExitOk : kExitRunFailed;
}

}  // namespace

void AddCheckCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Check results against baselines and claims; exit 1 on any regression");
  cmd->add_option("RESULTS", args->results, "run folders, or folders of them (results/)")
      ->type_name("")
      ->required();
  cmd->add_option("--baseline", args->baselines, "baseline file (repeatable)")->type_name("FILE");
  cmd->add_option("--claims", args->claims, "claims file (repeatable)")->type_name("FILE");
  cmd->add_option("--only", args->only,
                  "check only the runs whose names match this shell pattern; repeatable")
      ->type_name("PATTERN");
  cmd->add_flag("--strict", args->strict, "a run not in any baseline fails the check");
  cmd->add_flag("--brief", args->brief, "print only the rows that are not a plain pass");
  cmd->add_option("--junit", args->junit, "write JUnit XML here")->type_name("FILE");
  cmd->add_option("--markdown", args->markdown, "write a Markdown summary here")->type_name("FILE");
  cmd->add_option("--html", args->html, "write an HTML report here")->type_name("FILE");
  cmd->add_option("--figure", args->figures, "a PNG to show in the HTML report (repeatable)")
      ->type_name("FILE");
  cmd->callback([args, exit_code] { *exit_code = DoCheck(*args); });
}

}  // namespace fb
