// forcebench tune: chooses DAHI parameters by derivative-free optimisation (NLopt) over a
// training set of runs, evaluating every batch of candidates on the sweep's pool of worker
// processes, then reports the start and the result on a separate validation set. The folder:
//   OUT/<name>/evaluations.csv   one row per objective evaluation, rewritten after each batch
//   OUT/<name>/tune.json         the problem, the start, the result, training and validation
//                                metrics (written last: the tuning is complete when it exists)
//   OUT/<name>/preset.json       the result as a preset file scenarios can name
//   OUT/<name>/runs/<run>_<tag>/ one result folder per run and candidate (metrics.json; the
//                                series only with keep_series); a rerun reuses them
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "tune/tune_file.h"

namespace fb {

struct TuneOptions {
  std::string out = "results";
  int jobs = 1;
  bool quiet = false;  // no progress lines
  // When it becomes true (core/stop_signal.h) the running runs stop at their next tick, no
  // further batch starts and nothing final (tune.json, preset.json) is written.
  const std::atomic<bool>* stop = nullptr;
  bool check_only = false;  // set the problem up and check it, run nothing
};

struct TuneSetResult {
  double objective = 0;  // J over the set's runs
  int failed = 0;        // runs that did not complete or lack a metric
};

struct TuneOutcome {
  bool stopped = false;
  int evaluations = 0;
  int batches = 0;
  std::vector<double> start, best;  // parameter values, in the tune file's order
  TuneSetResult train_start, train_best;
  bool has_validation = false;
  TuneSetResult valid_start, valid_best;
  std::string folder;  // OUT/<name>
  int training_runs = 0, validation_runs = 0;
  double wall_s = 0;
};

// Sets the problem up (every run loaded and checked: a DAHI controller of the tuned mode;
// the start and both corners of the bounds load as scenarios), then optimises. Throws
// InputError naming the tune file for bad input, before anything runs.
TuneOutcome RunTune(const TuneSpec& spec, const TuneOptions& opt);

}  // namespace fb
