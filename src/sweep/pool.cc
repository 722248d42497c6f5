#include "sweep/pool.h"

#include <fcntl.h>
#include <malloc.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <memory>
#include <sstream>

#include "core/errors.h"
#include "core/stop_signal.h"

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

// The running workers' pids, for KillPoolWorkers (read from a signal handler).
std::atomic<std::atomic<pid_t>*> g_slots{nullptr};
std::atomic<int> g_slot_count{0};

// Publishes a table of `n` worker slots while it lives.
class WorkerSlots {
 public:
  explicit WorkerSlots(int n) : slots_(new std::atomic<pid_t>[static_cast<size_t>(n)]), n_(n) {
    for (int i = 0; i < n; ++i) slots_[i].store(0);
    g_slots.store(slots_.get());
    g_slot_count.store(n);
  }
  ~WorkerSlots() {
    g_slot_count.store(0);
    g_slots.store(nullptr);
  }
  WorkerSlots(const WorkerSlots&) = delete;
  WorkerSlots& operator=(const WorkerSlots&) = delete;
  void Add(pid_t pid) {
    for (int i = 0; i < n_; ++i)
      if (slots_[i].load() == 0) {
        slots_[i].store(pid);
        return;
      }
  }
  void Remove(pid_t pid) {
    for (int i = 0; i < n_; ++i)
      if (slots_[i].load() == pid) slots_[i].store(0);
  }

 private:
  std::unique_ptr<std::atomic<pid_t>[]> slots_;
  int n_;
};

// The signals a worker handles itself; blocked around fork so none is lost between the fork
// and the worker's own handlers.
sigset_t StopSignals() {
  sigset_t set;
  sigemptyset(&set);
  for (int sig : {SIGINT, SIGTERM, SIGUSR1}) sigaddset(&set, sig);
  return set;
}

// The child: output to logs/<task>.log, run the task, leave without running the parent's
// atexit handlers or flushing its buffers twice. With stoppable, SIGINT/SIGTERM/SIGUSR1 stop
// the task at a tick boundary and the worker exits 128 + signal having written nothing of it.
[[noreturn]] void Child(const SweepFolder& f, const SweepTask& t, bool stoppable,
                        const sigset_t& old_mask) {
  if (stoppable) InstallStopHandlers();  // its own flag, and no hook of the parent's
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  const std::string log = f.Path("logs/" + t.name + ".log");
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  int rc = 3;
  try {
    rc = RunTaskHere(f, t, stoppable ? &StopRequested() : nullptr);
    if (rc == kTaskInterrupted) rc = 128 + StopSignalNumber();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "forcebench: task %s: %s\n", t.name.c_str(), e.what());
  }
  std::fflush(nullptr);
  _exit(rc);
}

}  // namespace

void KillPoolWorkers() {
  std::atomic<pid_t>* slots = g_slots.load();
  const int n = g_slot_count.load();
  if (slots == nullptr) return;
  for (int i = 0; i < n; ++i) {
    const pid_t pid = slots[i].load();
    if (pid > 0) kill(pid, SIGKILL);
  }
}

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
  WorkerSlots slots(opt.jobs);
  const sigset_t stop_signals = StopSignals();
  while (next < todo.size() || !running.empty()) {
    if (!rep.stopped && opt.stop && opt.stop->load()) {
      // Stop: no further task starts; the running ones end at their next tick boundary.
      rep.stopped = true;
      rep.not_started = static_cast<int>(todo.size() - next);
      for (const auto& w : running) kill(w.first, SIGUSR1);
      std::fprintf(log, "%s stop requested: %zu running tasks asked to stop, %d not started\n",
                   Stamp().c_str(), running.size(), rep.not_started);
      std::fflush(log);
    }
    while (!rep.stopped && next < todo.size() && static_cast<int>(running.size()) < opt.jobs) {
      const SweepTask* t = todo[next++];
      sigset_t old_mask;
      pthread_sigmask(SIG_BLOCK, &stop_signals, &old_mask);
      const pid_t pid = fork();
      if (pid < 0) {
        const int err = errno;
        pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
        throw InputError(std::string("cannot start a worker: ") + strerror(err));
      }
      if (pid == 0) Child(f, *t, opt.stop != nullptr, old_mask);
      running[pid] = {t, Clock::now()};
      slots.Add(pid);
      pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
    }
    if (running.empty()) break;
    int status = 0;
    // Polled, so that a stop request is seen within a few milliseconds however long a task is.
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      const struct timespec nap = {0, 20 * 1000 * 1000};
      nanosleep(&nap, nullptr);  // a signal ends it early
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw InputError(std::string("waiting for workers: ") + strerror(errno));
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    slots.Remove(pid);
    const SweepTask& t = *it->second.first;
    const double task_s = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    running.erase(it);
    const bool signaled = WIFSIGNALED(status);
    const int code = signaled ? WTERMSIG(status) : WEXITSTATUS(status);
    if (rep.stopped && (signaled || code != 0)) {
      // Stopped: nothing of the task was written, a rerun of the sweep runs it again.
      ++rep.interrupted;
      std::fprintf(log, "%s task %d %s %s: interrupted (%.2f s)\n", Stamp().c_str(), t.index,
                   t.id.c_str(), t.name.c_str(), task_s);
      std::fflush(log);
      continue;
    }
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
  std::fprintf(log, "%s %s: ran %d, %d not completed, %.1f s wall\n", Stamp().c_str(),
               rep.stopped ? "stopped" : "end", rep.ran, rep.failed, rep.wall_s);
  std::fclose(log);
  return rep;
}

}  // namespace fb
