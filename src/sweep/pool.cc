#include "sweep/pool.h"

#include <fcntl.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.h"

namespace fb {
namespace {

using Clock = std::chrono::steady_clock;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Duration(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else
    std::snprintf(buf, sizeof(buf), "%ld:%02ld", t / 60, t % 60);
  return buf;
}

std::string Stamp() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

// The child: output to logs/<task>.log, run the task, leave without running the parent's
// atexit handlers or flushing its buffers twice.
[[noreturn]] void Child(const SweepFolder& f, const SweepTask& t) {
  const std::string log = f.Path("logs/" + t.name + ".log");
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  int rc = 3;
  try {
    rc = RunTaskHere(f, t);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "forcebench: task %s: %s\n", t.name.c_str(), e.what());
  }
  std::fflush(nullptr);
  _exit(rc);
}

}  // namespace

std::string TaskOutcome(const SweepFolder& f, const SweepTask& t) {
  const std::string dir = f.TaskDir(t);
  try {
    if (std::filesystem::exists(dir + "/metrics.json"))
      return nlohmann::json::parse(ReadText(dir + "/metrics.json"))
          .at("outcome")
          .at("status")
          .get<std::string>();
    if (std::filesystem::exists(dir + "/failure.json"))
      return nlohmann::json::parse(ReadText(dir + "/failure.json"))
          .at("outcome")
          .get<std::string>();
  } catch (const std::exception&) {
    return "damaged";
  }
  return "missing";
}

PoolReport RunLocalPool(const SweepFolder& f, const std::vector<SweepTask>& tasks,
                        const PoolOptions& opt) {
  PoolReport rep;
  rep.total = static_cast<int>(tasks.size());
  // Hashed once here, not once per forked worker.
  const std::string& binary = BinaryFingerprint();
  std::vector<const SweepTask*> todo;
  for (const SweepTask& t : tasks) {
    if (!opt.force && TaskComplete(f, t, binary))
      ++rep.skipped;
    else
      todo.push_back(&t);
  }
  std::FILE* log = std::fopen(f.Path("sweep.log").c_str(), "a");
  if (log == nullptr) throw InputError(f.Path("sweep.log") + ": cannot be written");
  std::fprintf(log, "%s start: %d tasks, %d with a complete result, %zu to run, -j %d\n",
               Stamp().c_str(), rep.total, rep.skipped, todo.size(), opt.jobs);
  std::fflush(log);
  if (!opt.quiet && rep.skipped > 0)
    std::fprintf(stderr, "sweep: %d of %d tasks have a complete result and are skipped\n",
                 rep.skipped, rep.total);

  const auto t0 = Clock::now();
  std::map<pid_t, std::pair<const SweepTask*, Clock::time_point>> running;
  size_t next = 0;
  int done = 0;
  std::fflush(nullptr);  // nothing buffered may be written twice by a child
  // Freed heap the workers would otherwise copy page by page on first write (copy-on-write).
  malloc_trim(0);
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < opt.jobs) {
      const SweepTask* t = todo[next++];
      const pid_t pid = fork();
      if (pid < 0) throw InputError(std::string("cannot start a worker: ") + strerror(errno));
      if (pid == 0) Child(f, *t);
      running[pid] = {t, Clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw InputError(std::string("waiting for workers: ") + strerror(errno));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const SweepTask& t = *it->second.first;
    const double task_s = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    running.erase(it);
    const bool signaled = WIFSIGNALED(status);
    const int code = signaled ? WTERMSIG(status) : WEXITSTATUS(status);
    if (signaled || code != 0) RecordTaskFailure(f, t, "crashed", CrashReason(signaled, code));
    const std::string outcome = TaskOutcome(f, t);
    ++done;
    ++rep.ran;
    if (outcome != "completed") ++rep.failed;
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    const double left = elapsed / done * (todo.size() - done);
    std::fprintf(log, "%s task %d %s %s: %s (%.2f s)\n", Stamp().c_str(), t.index, t.id.c_str(),
                 t.name.c_str(), outcome.c_str(), task_s);
    std::fflush(log);
    if (opt.quiet) continue;
    if (opt.progress) {
      const int width = 30;
      const int fill = static_cast<int>(width * done / std::max<size_t>(todo.size(), 1));
      std::fprintf(stderr, "\r[%s%s] %d/%zu  %d failed  %s left \033[K",
                   std::string(fill, '#').c_str(), std::string(width - fill, '.').c_str(), done,
                   todo.size(), rep.failed, Duration(left).c_str());
      if (outcome != "completed")
        std::fprintf(stderr, "\r\033[Ksweep: task %s: %s\n", t.name.c_str(), outcome.c_str());
    } else {
      std::fprintf(stderr, "[%d/%zu] %s: %s (%.2f s, %s left)\n", done, todo.size(), t.name.c_str(),
                   outcome.c_str(), task_s, Duration(left).c_str());
    }
  }
  if (opt.progress && !opt.quiet) std::fprintf(stderr, "\r\033[K");
  rep.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::fprintf(log, "%s end: ran %d, %d not completed, %.1f s wall\n", Stamp().c_str(), rep.ran,
               rep.failed, rep.wall_s);
  std::fclose(log);
  return rep;
}

}  // namespace fb
