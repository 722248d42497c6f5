#include "support/test_support.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace fb::test {

std::string SourceDir() { return FB_SOURCE_DIR; }
std::string CliPath() {
  const char* other = std::getenv("FORCEBENCH_TEST_CLI");
  return other && *other ? other : FB_CLI_PATH;
}

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

std::string TempDir(const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path base = fs::temp_directory_path() / "forcebench-tests";
  fs::create_directories(base);
  std::string tmpl = (base / (tag + "-XXXXXX")).string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  return tmpl;
}

CliResult RunCli(const std::string& args, const std::string& env) {
  const std::string dir = TempDir("cli");
  const std::string cmd = "cd '" + SourceDir() + "' && " + env + " '" + CliPath() + "' " + args +
                          " >'" + dir + "/out' 2>'" + dir + "/err' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadFile(dir + "/out");
  r.err = ReadFile(dir + "/err");
  std::filesystem::remove_all(dir);
  return r;
}

BackgroundCli::BackgroundCli(const std::string& args, const std::string& env)
    : dir_(TempDir("bg")) {
  const std::string cmd = "cd '" + SourceDir() + "' && exec env " + env + " '" + CliPath() + "' " +
                          args + " >'" + dir_ + "/out' 2>'" + dir_ + "/err' </dev/null";
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid_, pid_);  // also here, so the group exists before the constructor returns
}

BackgroundCli::~BackgroundCli() {
  if (!ended_ && pid_ > 0) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  std::filesystem::remove_all(dir_);
}

bool BackgroundCli::Running() {
  if (ended_) return false;
  if (waitpid(pid_, &status_, WNOHANG) == pid_) ended_ = true;
  return !ended_;
}

bool BackgroundCli::WaitFor(const std::function<bool()>& event, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!event()) {
    if (!Running() || std::chrono::steady_clock::now() > until) return event();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

CliResult BackgroundCli::Wait(double timeout_s) {
  WaitFor([] { return false; }, timeout_s);
  if (Running()) {
    kill(-pid_, SIGKILL);
    waitpid(pid_, &status_, 0);
    ended_ = true;
  }
  CliResult r;
  r.exit_code = WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  r.out = ReadFile(dir_ + "/out");
  r.err = ReadFile(dir_ + "/err");
  return r;
}

}  // namespace fb::test
