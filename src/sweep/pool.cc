#include "sweep/pool.h"

#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <sstream>

#include "core/errors.h"
#include "core/file_text.h"
#include "core/stop_signal.h"
#include "core/throttle.h"

namespace fb {
namespace {

using Clock = std::chrono::steady_clock;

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

// One task index over a worker's socket; false when the other end has closed. A signal does
// not cut a message short.
bool RecvIndex(int fd, std::uint32_t* k) {
  for (;;) {
    const ssize_t n = recv(fd, k, sizeof(*k), MSG_WAITALL);
    if (n == static_cast<ssize_t>(sizeof(*k))) return true;
    if (n < 0 && errno == EINTR) continue;
    return false;
  }
}

bool SendIndex(int fd, std::uint32_t k) {
  for (;;) {
    const ssize_t n = send(fd, &k, sizeof(k), MSG_NOSIGNAL);
    if (n == static_cast<ssize_t>(sizeof(k))) return true;
    if (n < 0 && errno == EINTR) continue;
    return false;
  }
}

// The running workers' pids, for KillPoolWorkers (read from a signal handler).
std::atomic<std::atomic<pid_t>*> g_slots{nullptr};
std::atomic<int> g_slot_count{0};

// Publishes a table of `n` worker pids while it lives.
class WorkerPids {
 public:
  explicit WorkerPids(int n) : slots_(new std::atomic<pid_t>[static_cast<size_t>(n)]), n_(n) {
    for (int i = 0; i < n; ++i) slots_[i].store(0);
    g_slots.store(slots_.get());
    g_slot_count.store(n);
  }
  ~WorkerPids() {
    g_slot_count.store(0);
    g_slots.store(nullptr);
  }
  WorkerPids(const WorkerPids&) = delete;
  WorkerPids& operator=(const WorkerPids&) = delete;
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

// A worker: a forked process that runs the tasks the pool sends it (their indices into the
// list to run, on the socket `fd`), one at a time, and answers each index once the task's
// result or failure record is written. Reusing the process across tasks spares every task a
// fork, the faults of a fresh heap and an exit. A task that crashes or aborts takes only its
// worker down, and the pool records it and starts another. Output goes to logs/<task>.log;
// the worker leaves without running the parent's atexit handlers or flushing its buffers
// twice. With stoppable, SIGINT/SIGTERM/SIGUSR1 stop its task at a tick boundary and the
// worker exits 128 + signal having written nothing of it.
[[noreturn]] void Worker(const SweepFolder& f, const std::vector<const SweepTask*>& todo, int fd,
                         bool stoppable, const sigset_t& old_mask) {
  if (stoppable) InstallStopHandlers();  // its own flag, and no hook of the parent's
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  std::uint32_t k = 0;
  while (RecvIndex(fd, &k)) {
    const SweepTask& t = *todo.at(k);
    const std::string log = f.Path("logs/" + t.name + ".log");
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) {
      dup2(out, STDOUT_FILENO);
      dup2(out, STDERR_FILENO);
      close(out);
    }
    int rc = 3;
    try {
      rc = RunTaskHere(f, t, stoppable ? &StopRequested() : nullptr);
      if (rc == kTaskInterrupted) rc = 128 + StopSignalNumber();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "forcebench: task %s: %s\n", t.name.c_str(), e.what());
    }
    std::fflush(nullptr);
    if (rc != 0) _exit(rc);  // the pool records the exit status as the task's crash
    if (!SendIndex(fd, k)) _exit(0);
  }
  _exit(0);  // the pool closed its end: no more tasks
}

struct WorkerSlot {
  pid_t pid = -1;
  int fd = -1;                      // the pool's end of the worker's socket
  const SweepTask* task = nullptr;  // the task it runs, or none (idle)
  std::uint32_t index = 0;          // that task's index into the list to run
  Clock::time_point start;
};

// Forks a worker. The child closes the pool's ends of the other workers' sockets, so that a
// worker's death is seen as the end of its own socket.
WorkerSlot StartWorker(const SweepFolder& f, const std::vector<const SweepTask*>& todo,
                       const std::vector<WorkerSlot>& others, bool stoppable, WorkerPids* pids) {
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw InputError(std::string("cannot start a worker: ") + strerror(errno));
  std::fflush(nullptr);  // nothing buffered may be written twice by a child
  const sigset_t stop_signals = StopSignals();
  sigset_t old_mask;
  pthread_sigmask(SIG_BLOCK, &stop_signals, &old_mask);
  const pid_t pid = fork();
  if (pid < 0) {
    const int err = errno;
    pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
    throw InputError(std::string("cannot start a worker: ") + strerror(err));
  }
  if (pid == 0) {
    close(sv[0]);
    for (const WorkerSlot& w : others) close(w.fd);
    Worker(f, todo, sv[1], stoppable, old_mask);
  }
  pids->Add(pid);
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  close(sv[1]);
  WorkerSlot w;
  w.pid = pid;
  w.fd = sv[0];
  return w;
}

// The wait status of a worker that has ended.
int Reap(pid_t pid, WorkerPids* pids) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw InputError(std::string("waiting for workers: ") + strerror(errno));
  pids->Remove(pid);
  return status;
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
      return nlohmann::json::parse(FileText(dir + "/metrics.json"))
          .at("outcome")
          .at("status")
          .get<std::string>();
    if (std::filesystem::exists(dir + "/failure.json"))
      return nlohmann::json::parse(FileText(dir + "/failure.json"))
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
  std::vector<WorkerSlot> workers;
  size_t next = 0;
  int done = 0;
  // Freed heap the workers would otherwise copy page by page on first write (copy-on-write).
  malloc_trim(0);
  WorkerPids pids(opt.jobs);
  const bool stoppable = opt.stop != nullptr;
  // Hands the next task to an idle worker (starting one when there are fewer than -j);
  // false when the worker turned out to be gone (it is reaped and dropped).
  auto assign = [&](WorkerSlot& w) {
    const auto k = static_cast<std::uint32_t>(next);
    if (!SendIndex(w.fd, k)) return false;
    w.task = todo[next++];
    w.index = k;
    w.start = Clock::now();
    return true;
  };
  // Bookkeeping for a finished task: its crash record, outcome, log line and progress.
  Throttle redraw(0.1);
  auto finish = [&](const SweepTask& t, double task_s, bool crashed, int status) {
    if (crashed) {
      const bool signaled = WIFSIGNALED(status);
      const int code = signaled ? WTERMSIG(status) : WEXITSTATUS(status);
      RecordTaskFailure(f, t, "crashed", CrashReason(signaled, code));
    }
    const std::string outcome = TaskOutcome(f, t);
    ++done;
    ++rep.ran;
    if (outcome != "completed") ++rep.failed;
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    const double left = elapsed / done * (todo.size() - done);
    std::fprintf(log, "%s task %d %s %s: %s (%.2f s)\n", Stamp().c_str(), t.index, t.id.c_str(),
                 t.name.c_str(), outcome.c_str(), task_s);
    std::fflush(log);
    if (opt.quiet) return;
    if (opt.progress) {
      const int width = 30;
      const int fill = static_cast<int>(width * done / std::max<size_t>(todo.size(), 1));
      // At most ten redraws a second, and the last one always.
      if (redraw.Due(elapsed) || static_cast<size_t>(done) == todo.size())
        std::fprintf(stderr, "\r[%s%s] %d/%zu  %d failed  %s left \033[K",
                     std::string(fill, '#').c_str(), std::string(width - fill, '.').c_str(), done,
                     todo.size(), rep.failed, Duration(left).c_str());
      if (outcome != "completed")
        std::fprintf(stderr, "\r\033[Ksweep: task %s: %s\n", t.name.c_str(), outcome.c_str());
    } else {
      std::fprintf(stderr, "[%d/%zu] %s: %s (%.2f s, %s left)\n", done, todo.size(), t.name.c_str(),
                   outcome.c_str(), task_s, Duration(left).c_str());
    }
  };
  for (;;) {
    if (!rep.stopped && opt.stop && opt.stop->load()) {
      // Stop: no further task starts; the running ones end at their next tick boundary.
      rep.stopped = true;
      rep.not_started = static_cast<int>(todo.size() - next);
      int asked = 0;
      for (const WorkerSlot& w : workers)
        if (w.task != nullptr) {
          kill(w.pid, SIGUSR1);
          ++asked;
        }
      next = todo.size();
      std::fprintf(log, "%s stop requested: %d running tasks asked to stop, %d not started\n",
                   Stamp().c_str(), asked, rep.not_started);
      std::fflush(log);
    }
    for (WorkerSlot& w : workers)
      if (w.task == nullptr && next < todo.size() && !assign(w)) {
        Reap(w.pid, &pids);
        close(w.fd);
        w.pid = -1;
      }
    workers.erase(std::remove_if(workers.begin(), workers.end(),
                                 [](const WorkerSlot& w) { return w.pid < 0; }),
                  workers.end());
    while (next < todo.size() && static_cast<int>(workers.size()) < opt.jobs) {
      workers.push_back(StartWorker(f, todo, workers, stoppable, &pids));
      if (!assign(workers.back()))
        throw InputError("cannot start a worker: it ended before its first task");
    }
    std::vector<pollfd> busy;
    for (const WorkerSlot& w : workers)
      if (w.task != nullptr) busy.push_back({w.fd, POLLIN, 0});
    if (busy.empty()) break;
    // A timeout, so that a stop request is seen within a moment however long a task is.
    const int ready = poll(busy.data(), busy.size(), stoppable ? 50 : -1);
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw InputError(std::string("waiting for workers: ") + strerror(errno));
    }
    for (const pollfd& p : busy) {
      if (p.revents == 0) continue;
      WorkerSlot& w = *std::find_if(workers.begin(), workers.end(),
                                    [&](const WorkerSlot& x) { return x.fd == p.fd; });
      const SweepTask& t = *w.task;
      const double task_s = std::chrono::duration<double>(Clock::now() - w.start).count();
      std::uint32_t k = 0;
      const bool answered = RecvIndex(w.fd, &k) && k == w.index;
      w.task = nullptr;
      if (answered) {
        // The next task first, so the worker does not wait on this one's bookkeeping.
        if (next < todo.size() && !assign(w)) {
          Reap(w.pid, &pids);
          close(w.fd);
          w.pid = -1;
        }
        finish(t, task_s, false, 0);
      } else {
        // The worker died with the task: its wait status is the task's outcome, unless the
        // pool is stopping, when nothing of the task was written and a rerun runs it again.
        const int status = Reap(w.pid, &pids);
        close(w.fd);
        w.pid = -1;
        const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        // A terminal's Ctrl-C reaches the workers too, maybe before the loop has seen it.
        const bool stopping = rep.stopped || (opt.stop && opt.stop->load());
        if (stopping && !clean) {
          ++rep.interrupted;
          std::fprintf(log, "%s task %d %s %s: interrupted (%.2f s)\n", Stamp().c_str(), t.index,
                       t.id.c_str(), t.name.c_str(), task_s);
          std::fflush(log);
        } else {
          finish(t, task_s, !clean, clean ? 0 : status);
        }
      }
    }
    workers.erase(std::remove_if(workers.begin(), workers.end(),
                                 [](const WorkerSlot& w) { return w.pid < 0; }),
                  workers.end());
  }
  for (WorkerSlot& w : workers) close(w.fd);  // no more tasks: every worker leaves
  for (WorkerSlot& w : workers) Reap(w.pid, &pids);
  if (opt.progress && !opt.quiet) std::fprintf(stderr, "\r\033[K");
  rep.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::fprintf(log, "%s %s: ran %d, %d not completed, %.1f s wall\n", Stamp().c_str(),
               rep.stopped ? "stopped" : "end", rep.ran, rep.failed, rep.wall_s);
  std::fclose(log);
  return rep;
}

}  // namespace fb
