// Helpers shared by the tests: paths, running the CLI, reading files.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>

namespace fb::test {

std::string SourceDir();  // the repository root
std::string CliPath();    // build/forcebench, or $FORCEBENCH_TEST_CLI (to try another build)
std::string ReadFile(const std::string& path);
void WriteFile(const std::string& path, const std::string& content);
// A fresh, empty temporary folder for one test.
std::string TempDir(const std::string& tag);

struct CliResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs build/forcebench with the arguments (a shell-quoted string), capturing both streams.
// env: shell variable assignments put before the command, e.g. "FORCEBENCH_MODELS='/x'".
CliResult RunCli(const std::string& args, const std::string& env = "");

// build/forcebench started in the background, in a process group of its own, so that a test can
// wait for an event the process causes (a file appearing) before it signals it, instead of
// racing a clock.
class BackgroundCli {
 public:
  explicit BackgroundCli(const std::string& args, const std::string& env = "");
  ~BackgroundCli();  // kills the process group if it is still running
  BackgroundCli(const BackgroundCli&) = delete;
  BackgroundCli& operator=(const BackgroundCli&) = delete;

  pid_t pid() const { return pid_; }  // also the process group's id
  bool Running();
  // Polls every 10 ms until event() holds or the process has ended (at most timeout_s);
  // returns whether event() held.
  bool WaitFor(const std::function<bool()>& event, double timeout_s = 600);
  // The exit code and both streams, once the process has ended (killed after timeout_s).
  CliResult Wait(double timeout_s = 900);

 private:
  std::string dir_;
  pid_t pid_ = -1;
  int status_ = -1;
  bool ended_ = false;
};

// s in single quotes for a shell command line.
std::string ShellQuote(const std::string& s);

}  // namespace fb::test
