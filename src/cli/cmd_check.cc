// forcebench check RESULTS... --baseline FILE [--claims FILE]... : the CI regression gate.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "cli/commands.h"
#include "core/errors.h"
#include "core/file_text.h"
#include "gate/baseline.h"
#include "gate/claims.h"
#include "gate/report.h"
#include "record/result_folder.h"
#include "scenario/json_strict.h"

namespace fb {
namespace {
namespace fs = std::filesystem;

struct CheckArgs {
  std::vector<std::string> results, baselines, claims, only, figures;
  std::string junit, markdown, html;
  bool strict = false, brief = false, allow_input_change = false;
};

void WriteText(const std::string& path, const std::string& text) {
  const fs::path p(path);
  std::error_code ec;
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  WriteFileAtomic(path, text);
}

// --html DIR writes DIR/index.html; a path ending in .html names the page itself, in its folder.
struct HtmlTarget {
  fs::path dir, page;
};
HtmlTarget HtmlTargetOf(const std::string& arg) {
  const fs::path p(arg);
  const std::string ext = p.extension().string();
  if (ext == ".html" || ext == ".htm")
    return {p.has_parent_path() ? p.parent_path() : fs::path("."), p};
  return {p, p / "index.html"};
}

// The images the report shows, each copied into the report's folder (an image already inside it
// stays where it is), so that the folder alone is the report: an uploaded CI artifact keeps them.
class ReportImages {
 public:
  explicit ReportImages(fs::path dir) : dir_(fs::absolute(dir).lexically_normal()) {}

  // src as the page links it, after copying the file to sub/<name>.png when it is outside.
  std::string Place(const fs::path& file, const std::string& sub, const std::string& name) {
    const fs::path abs = fs::absolute(file).lexically_normal();
    const fs::path rel = abs.lexically_relative(dir_);
    if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
    std::string stem = name;
    for (int i = 2; !taken_.insert(sub + "/" + stem).second; ++i)
      stem = name + "-" + std::to_string(i);
    const std::string to = sub + "/" + stem + ".png";
    std::error_code ec;
    fs::create_directories(dir_ / sub, ec);
    // Through WriteFileAtomic: an image is never seen half-copied.
    WriteFileAtomic((dir_ / to).string(), FileText(abs.string()));
    return to;
  }

 private:
  fs::path dir_;
  std::set<std::string> taken_;
};

// The contact sheet of a run folder: the key frames' sheet, else that of the full frame sequence.
std::string ContactSheet(const std::string& dir) {
  for (const fs::path& sheet :
       {fs::path(dir) / "contact_sheet.png", fs::path(dir) / "frames" / "contact_sheet.png"})
    if (fs::is_regular_file(sheet)) return sheet.string();
  return "";
}

int DoCheck(const CheckArgs& a) {
  if (a.baselines.empty() && a.claims.empty())
    throw InputError("check: give a --baseline FILE, a --claims FILE or both");
  for (const std::string& f : a.figures)
    if (!fs::is_regular_file(f)) throw InputError("--figure " + f + ": no such file");
  if (!a.html.empty() && fs::is_directory(HtmlTargetOf(a.html).page))
    throw InputError("--html " + a.html + ": " + HtmlTargetOf(a.html).page.string() +
                     " is a folder");
  std::map<std::string, std::string> folders;
  const gate::RunSet runs = gate::LoadResults(a.results, LoadStrictJsonFile, &folders);
  gate::CheckReport report;
  report.strict = a.strict;
  report.allow_input_change = a.allow_input_change;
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
  const gate::InputSet inputs =
      baselines.empty() ? gate::InputSet{} : gate::ReadInputs(runs, folders, LoadStrictJsonFile);
  for (const gate::Baseline& b : baselines) {
    const std::string warning = gate::InputsWarning(b);
    if (!warning.empty()) std::fprintf(stderr, "forcebench: warning: %s\n", warning.c_str());
    const auto rows = gate::CompareToBaseline(b, runs, inputs, a.only);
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
    const HtmlTarget t = HtmlTargetOf(a.html);
    std::error_code ec;
    fs::create_directories(t.dir, ec);
    ReportImages images(t.dir);
    std::vector<gate::HtmlImage> figures, sheets;
    for (const std::string& f : a.figures)
      figures.push_back(
          {fs::path(f).stem().string(), images.Place(f, "figures", fs::path(f).stem().string())});
    for (const gate::CheckedRun& c : gate::CheckedRuns(report)) {
      const auto dir = folders.find(c.run);
      const std::string sheet = dir == folders.end() ? "" : ContactSheet(dir->second);
      if (sheet.empty()) continue;
      const std::string state = c.failed ? " (FAIL)" : c.input_changed ? " (input changed)" : "";
      sheets.push_back({c.run + state, images.Place(sheet, "contact_sheets", c.run)});
    }
    WriteText(t.page.string(), gate::Html(report, figures, sheets));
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
  cmd->add_flag("--allow-input-change", args->allow_input_change,
                "a run made from other inputs than its baseline's (scenario, model.xml, "
                "controller or plugin, forcebench or MuJoCo version) is reported, not failed");
  cmd->add_flag("--brief", args->brief, "print only the rows that are not a plain pass");
  cmd->add_option("--junit", args->junit, "write JUnit XML here")->type_name("FILE");
  cmd->add_option("--markdown", args->markdown, "write a Markdown summary here")->type_name("FILE");
  cmd->add_option("--html", args->html,
                  "write an HTML report into this folder (DIR/index.html), with a copy of every "
                  "image it shows; a path ending in .html names the page, in its folder")
      ->type_name("DIR");
  cmd->add_option("--figure", args->figures, "a PNG to show in the HTML report (repeatable)")
      ->type_name("FILE");
  cmd->callback([args, exit_code] { *exit_code = DoCheck(*args); });
}

}  // namespace fb
