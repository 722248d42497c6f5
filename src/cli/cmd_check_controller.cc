// forcebench check-controller [PLUGIN|NAME]... : the controller contract (control/contract.h),
// the checks tests/controller_contract_test.cc runs on the built-in controllers, on a plugin's
// controllers or on named ones. Each controller is checked in a forked process, so a plugin
// that crashes (or throws from its noexcept Update) is reported, not fatal.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>

#include "cli/alloc_count.h"
#include "cli/commands.h"
#include "control/contract.h"
#include "control/plugin_loader.h"
#include "core/errors.h"
#include "core/text.h"

namespace fb {
namespace {

struct Row {
  std::string controller, check, result, detail;
};

// The contract in a child process; one line per check back through a pipe:
// check \t passed|failed|skipped \t detail.
std::vector<Row> CheckIsolated(const ControllerEntry& e, double period_s) {
  int fd[2];
  if (pipe(fd) != 0) throw InputError("check-controller: cannot create a pipe");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw InputError("check-controller: cannot fork");
  if (pid == 0) {
    close(fd[0]);
    ContractOptions opt;
    opt.period_s = period_s;
    opt.allocations = ThreadAllocations;
    // One line per check as soon as it ran: a crash loses only the check it happened in.
    for (const std::string& check : ContractCheckNames()) {
      const ContractResult r = RunContractCheck(e, check, opt);
      const std::string line = r.check + "\t" +
                               (r.skipped  ? "skipped"
                                : r.passed ? "passed"
                                           : "failed") +
                               "\t" + OneLine(r.detail) + "\n";
      for (size_t done = 0; done < line.size();) {
        const ssize_t n = write(fd[1], line.data() + done, line.size() - done);
        if (n <= 0) _exit(3);
        done += static_cast<size_t>(n);
      }
    }
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(fd[0], buf, sizeof(buf))) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    text.append(buf, static_cast<size_t>(n));
  }
  close(fd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::vector<Row> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const size_t a = line.find('\t'), b = line.find('\t', a + 1);
    rows.push_back(
        {e.name(), line.substr(0, a), line.substr(a + 1, b - a - 1), line.substr(b + 1)});
  }
  const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!clean) {
    // The check that was running when the process ended, and those after it.
    const std::string why =
        WIFSIGNALED(status)
            ? std::string("the process died of signal ") + std::to_string(WTERMSIG(status)) + " (" +
                  strsignal(WTERMSIG(status)) + ")"
            : "the process exited with status " + std::to_string(WEXITSTATUS(status));
    const std::vector<std::string>& names = ContractCheckNames();
    const size_t ran = rows.size();
    for (size_t i = ran; i < names.size(); ++i)
      rows.push_back({e.name(), names[i], "failed", i == ran ? why : "not run: " + why});
  }
  return rows;
}

}  // namespace

void AddCheckControllerCommand(CLI::App& app, int* exit_code) {
  struct Args {
    std::vector<std::string> targets;
    double period_s = 0.004;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "check-controller",
      "Run the controller contract (built from its defaults: reset and determinism, finite "
      "outputs, non-finite input held and flagged, the sign convention, no allocation in "
      "Update) on a plugin's controllers, on named controllers, or on every one. Exit 1 when a "
      "check fails");
  cmd->add_option("TARGET", a->targets,
                  "plugin files (.so) or folders of them, or controller names; none: every "
                  "registered controller")
      ->type_name("");
  AddPluginOption(cmd);
  cmd->add_option("--period", a->period_s, "control period T the controllers are built for [s]")
      ->type_name("SECONDS")
      ->capture_default_str();
  cmd->callback([a, exit_code] {
    if (!(a->period_s > 0.0 && a->period_s <= 1.0))
      throw InputError("--period: expected a period in (0, 1] s, got " +
                       std::to_string(a->period_s));
    std::vector<const ControllerEntry*> todo;
    for (const std::string& t : a->targets) {
      std::error_code ec;
      if (std::filesystem::exists(t, ec) || t.find('/') != std::string::npos ||
          (t.size() > 3 && t.compare(t.size() - 3, 3, ".so") == 0)) {
        std::set<std::string> files;
        for (const std::string& f : LoadPlugins({t}))
          files.insert(std::filesystem::canonical(f, ec).string());
        for (const ControllerEntry& e : ControllerRegistry())
          if (files.count(e.origin)) todo.push_back(FindController(e.name()));
        continue;
      }
      const ControllerEntry* e = FindController(t);
      if (e == nullptr) {
        std::vector<std::string> names;
        for (const ControllerEntry& c : ControllerRegistry()) names.push_back(c.name());
        throw InputError(Quoted(t) + ": neither a plugin file nor a registered controller" +
                         DidYouMean(t, names) + "; registered: " + NameList(names) +
                         " (forcebench list shows the controllers)");
      }
      todo.push_back(e);
    }
    if (a->targets.empty())
      for (const ControllerEntry& e : ControllerRegistry())
        todo.push_back(FindController(e.name()));
    int passed = 0, failed = 0;
    std::printf("%-20s %-30s %-8s %s\n", "controller", "check", "result", "detail");
    for (const ControllerEntry* e : todo)
      for (const Row& r : CheckIsolated(*e, a->period_s)) {
        std::printf("%-20s %-30s %-8s %s\n", r.controller.c_str(), r.check.c_str(),
                    r.result.c_str(), r.detail.c_str());
        (r.result == "failed" ? failed : passed) += 1;
      }
    std::printf("%d passed, %d failed\n", passed, failed);
    *exit_code = failed == 0 ? kExitOk : kExitRunFailed;
  });
}

}  // namespace fb
