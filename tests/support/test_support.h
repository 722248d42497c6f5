// Helpers shared by the tests: paths, running the CLI, reading files.
#pragma once

#include <string>

namespace fb::test {

std::string SourceDir();  // the repository root
std::string CliPath();    // build/forcebench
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
CliResult RunCli(const std::string& args);

}  // namespace fb::test
