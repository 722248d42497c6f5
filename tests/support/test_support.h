// Helpers shared by the tests: paths, running the CLI, reading files.
#pragma once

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

// s in single quotes for a shell command line.
std::string ShellQuote(const std::string& s);

}  // namespace fb::test
