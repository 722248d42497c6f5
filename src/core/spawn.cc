#include "core/spawn.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

extern char** environ;

namespace fb {

ChildResult SpawnAndWait(const std::string& program, std::vector<std::string> args,
                         const std::string& stderr_path) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, stderr_path.empty() ? "/dev/null" : stderr_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ChildResult r;
  pid_t pid = -1;
  r.spawn_error = posix_spawn(&pid, program.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (r.spawn_error != 0) return r;
  while (wait4(pid, &r.status, 0, &r.usage) < 0) {
    if (errno == EINTR) continue;
    r.spawn_error = errno;  // e.g. ECHILD: the status is not known
    break;
  }
  return r;
}

}  // namespace fb
