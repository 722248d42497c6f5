// Tune files: a strict JSON description of one tuning problem for `forcebench tune` — which
// DAHI parameters to choose, within which bounds, over which training and validation runs, by
// which objective and with which NLopt algorithm. Loading checks the file's own shape and
// values; whether the runs fit the problem (a DAHI controller of the tuned mode) is checked
// when the problem is set up (tune.h), before anything runs.
#pragma once

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace fb {

inline constexpr int kTuneSchemaVersion = 1;

// One set of runs: a scenario file (resolved path) and run-name patterns within it.
struct TuneRuns {
  std::string file;
  std::vector<std::string> only;
};

// A tuned parameter: a key of the DAHI controller section, its bounds and its start. The
// optimiser works on u in [0, 1]: x = low (high/low)^u (log scale) or low + u (high − low).
struct TuneParameter {
  std::string name;  // alpha_per_N, beta_s_per_N, U or sigma_max
  double low = 0, high = 0;
  bool has_start = false;
  double start = 0;  // when has_start; else the first training run's value
  bool log = true;
};

// A term of the objective: weight × (the metric reduced over the runs).
struct TuneTerm {
  std::string pointer;  // into metrics.json
  double weight = 1;
  bool max_reduce = false;  // false: mean over the runs; true: the largest
};

// A soft limit: weight × (the mean over the runs of how far the metric lies beyond the bound).
struct TuneLimit {
  std::string pointer;
  bool upper = true;  // "max": penalise value − bound > 0; "min": bound − value > 0
  double bound = 0;
  double weight = 1;
};

struct TuneSpec {
  std::string source;  // the tune file
  std::string name;
  std::string description;
  std::string mode;  // "recip" or "exp"
  std::vector<TuneRuns> training;
  std::vector<TuneRuns> validation;
  std::vector<Override> set;  // applied to every training and validation run
  std::vector<TuneParameter> parameters;
  std::vector<TuneTerm> terms;
  std::vector<TuneLimit> limits;
  double failed_run_cost = 1000;
  std::string algorithm = "LN_SBPLX";
  int max_evaluations = 40;  // per start
  int starts = 1;
  std::uint64_t seed = 1;
  double xtol_rel = 1e-3;
  double initial_step = 0.1;  // in u, for the local algorithms
  bool keep_series = false;
  std::string preset_name;     // default: name
  nlohmann::ordered_json doc;  // the file as loaded
};

// Loads and checks a tune file. Throws InputError "<file>: <ptr>: <message>".
TuneSpec LoadTuneFile(const std::string& path);
TuneSpec LoadTuneJson(const nlohmann::json& doc, const std::string& source);

// The NLopt algorithms a tune file may name.
const std::vector<std::string>& TuneAlgorithms();

// The tune-file reference in Markdown (docs/reference/tune.md), from the key table the loader
// checks against.
void PrintTuneReference(std::FILE* out);

}  // namespace fb
