// Running another program as a child process: no shell (arguments are passed as they are), no
// standard input, and its exit status and resource use once it ends.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>

#include <string>
#include <vector>

namespace fb {

struct ChildResult {
  int spawn_error = 0;  // errno of posix_spawn or wait4; the fields below are valid only when 0
  int status = 0;       // as waitpid reports it
  rusage usage{};       // the child's, from wait4 (ru_maxrss: its peak resident set, KiB)
  bool Succeeded() const {
    return spawn_error == 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
};

// Runs program (a path; args[0] is its argv[0]) with stdin and stdout on /dev/null and stderr
// into stderr_path (truncated; "" for /dev/null), and waits for it (through EINTR).
ChildResult SpawnAndWait(const std::string& program, std::vector<std::string> args,
                         const std::string& stderr_path = "");

}  // namespace fb
