// The local backend: a pool of isolated worker processes. Tasks run in forked workers, one
// task at a time each, a worker reused for the next task; a crash or an abort of one takes
// down only its worker, is recorded as that task's outcome ("crashed") and a new worker goes
// on with the sweep; a divergence is an ordinary outcome recorded by the run itself.
#pragma once

#include <atomic>
#include <cstdio>
#include <string>
#include <vector>

#include "sweep/task_store.h"

namespace fb {

struct PoolOptions {
  int jobs = 1;
  bool force = false;     // rerun tasks whose complete result matches
  bool progress = false;  // a progress bar on stderr (a terminal); else plain lines
  bool quiet = false;     // neither
  // When set and it becomes true (core/stop_signal.h), no further task starts, each running
  // worker is asked to stop (SIGUSR1: at its next tick boundary, writing nothing of the task)
  // and the pool returns once all have ended. The workers install the stop handlers themselves.
  const std::atomic<bool>* stop = nullptr;
};

struct PoolReport {
  int total = 0;
  int skipped = 0;  // complete results reused
  int ran = 0;
  int failed = 0;        // ran, and the outcome was not "completed"
  bool stopped = false;  // opt.stop ended the pool early
  int interrupted = 0;   // stopped while running: nothing of the task written
  int not_started = 0;   // left when the pool stopped
  double wall_s = 0.0;
};

// Runs every task that has no complete result (all with force), at most opt.jobs at once.
// Appends one line per finished task to <sweep>/sweep.log.
PoolReport RunLocalPool(const SweepFolder& f, const std::vector<SweepTask>& tasks,
                        const PoolOptions& opt);

// SIGKILL to every worker the running pool has; async-signal-safe (a second signal's hook).
void KillPoolWorkers();

// The outcome a task's folder records: metrics.json's /outcome/status, failure.json's
// outcome, or "missing".
std::string TaskOutcome(const SweepFolder& f, const SweepTask& t);

}  // namespace fb
