#include "tune/tune.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <nlopt.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "core/build_info.h"
#include "core/errors.h"
#include "core/rng.h"
#include "record/result_folder.h"
#include "runner/schema.h"
#include "sweep/expand.h"
#include "sweep/hash.h"
#include "sweep/pool.h"
#include "sweep/task_store.h"

namespace fb {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

// One run of a training or validation set: a run name within a scenario file.
struct RunRef {
  std::string file;
  std::string name;
};

// What one run gave for one candidate.
struct RunValues {
  std::string outcome = "missing";
  std::vector<double> metrics;  // per term, then per limit; NaN when missing
  bool ok = false;              // completed, every metric a finite number
};

// One candidate evaluated on one set of runs.
struct Evaluation {
  std::vector<double> x;
  std::vector<RunValues> runs;
  std::vector<double> terms;  // per term its reduced value, per limit its mean excess
  double objective = 0;
  int failed = 0;
  std::string invalid;  // the scenario's message when the candidate does not load
};

std::string Num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

std::string Short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

double FromUnit(const TuneParameter& p, double u) {
  u = std::min(1.0, std::max(0.0, u));
  return p.log ? p.low * std::pow(p.high / p.low, u) : p.low + u * (p.high - p.low);
}

double ToUnit(const TuneParameter& p, double x) {
  return p.log ? std::log(x / p.low) / std::log(p.high / p.low) : (x - p.low) / (p.high - p.low);
}

// The candidate's tag in its runs' names: the same values give the same folders, so a
// repeated candidate (or a rerun) reuses its results.
std::string Tag(const std::vector<double>& x) {
  std::string text;
  for (double v : x) {
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.17g;", v);
    text += buf;
  }
  return HexId(Fnv1a64(text)).substr(0, 10);
}

std::vector<Override> Overrides(const TuneSpec& spec, const std::vector<double>& x) {
  std::vector<Override> ov = {{"/outputs/key_frames", false, "the tune (no key frames)"}};
  ov.insert(ov.end(), spec.set.begin(), spec.set.end());
  for (size_t i = 0; i < x.size(); ++i)
    ov.push_back({"/control/controller/" + spec.parameters[i].name, json(x[i]),
                  "the tuned parameter " + spec.parameters[i].name});
  return ov;
}

SweepTask MakeTask(const TuneSpec& spec, const RunRef& r, const std::vector<double>& x) {
  const std::vector<Scenario> loaded = LoadScenarioFile(r.file, Overrides(spec, x), {r.name});
  SweepTask t;
  t.name = r.name + "_" + Tag(x);
  t.base = r.name;
  ordered_json resolved = loaded.at(0).resolved;
  resolved["name"] = t.name;
  t.scenario = LoadScenarioJson(json::parse(resolved.dump()), "run " + t.name).at(0).resolved;
  t.id = TaskIdOf(t.scenario);
  return t;
}

std::string Where(const TuneSpec& spec, const char* set, size_t i) {
  return spec.source + ": /" + set + "/" + std::to_string(i);
}

// Every run of a set, checked to be a DAHI controller of the tuned mode.
std::vector<RunRef> LoadSet(const TuneSpec& spec, const std::vector<TuneRuns>& set, const char* key,
                            std::vector<ordered_json>* controllers) {
  std::vector<RunRef> out;
  std::set<std::string> seen;
  for (size_t i = 0; i < set.size(); ++i) {
    std::vector<Scenario> runs;
    try {
      runs = LoadScenarioFile(set[i].file, Overrides(spec, {}), set[i].only);
    } catch (const InputError& e) {
      throw InputError(Where(spec, key, i) + ": " + e.what());
    }
    if (runs.empty())
      throw InputError(Where(spec, key, i) + "/only: no run of " + set[i].file +
                       " matches these patterns");
    for (const Scenario& s : runs) {
      if (s.controller.type != "dahi" || s.controller.mode != spec.mode)
        throw InputError(Where(spec, key, i) + ": run " + s.name + " is controller " +
                         s.controller.type + (s.controller.mode.empty() ? "" : " ") +
                         s.controller.mode + ", expected dahi " + spec.mode +
                         " (select runs with \"only\")");
      if (!seen.insert(s.name).second)
        throw InputError(Where(spec, key, i) + ": run " + s.name + " is named twice in /" + key);
      out.push_back({set[i].file, s.name});
      if (controllers) controllers->push_back(s.resolved["control"]["controller"]);
    }
  }
  return out;
}

// The metrics of every task, then the objective (tune_file.h, /objective).
Evaluation Score(const TuneSpec& spec, const SweepFolder& f, const std::vector<SweepTask>& tasks,
                 const std::vector<double>& x) {
  Evaluation e;
  e.x = x;
  const size_t nt = spec.terms.size(), nl = spec.limits.size();
  std::vector<std::string> ptrs;
  for (const TuneTerm& t : spec.terms) ptrs.push_back(t.pointer);
  for (const TuneLimit& l : spec.limits) ptrs.push_back(l.pointer);
  for (const SweepTask& t : tasks) {
    RunValues v;
    v.outcome = TaskOutcome(f, t);
    v.metrics.assign(ptrs.size(), std::numeric_limits<double>::quiet_NaN());
    v.ok = v.outcome == "completed";
    if (v.ok) {
      std::ifstream in(f.TaskDir(t) + "/metrics.json");
      json m;
      try {
        m = json::parse(in);
      } catch (const std::exception&) {
        v.ok = false;
      }
      for (size_t k = 0; k < ptrs.size() && v.ok; ++k) {
        const json::json_pointer p(ptrs[k]);
        if (m.contains(p) && m[p].is_number()) v.metrics[k] = m[p].get<double>();
        if (!std::isfinite(v.metrics[k])) v.ok = false;
      }
    }
    if (!v.ok) ++e.failed;
    e.runs.push_back(std::move(v));
  }
  e.terms.assign(nt + nl, 0.0);
  int ok = 0;
  for (const RunValues& v : e.runs) {
    if (!v.ok) continue;
    ++ok;
    for (size_t k = 0; k < nt; ++k)
      e.terms[k] = spec.terms[k].max_reduce
                       ? (ok == 1 ? v.metrics[k] : std::max(e.terms[k], v.metrics[k]))
                       : e.terms[k] + v.metrics[k];
    for (size_t k = 0; k < nl; ++k) {
      const TuneLimit& l = spec.limits[k];
      const double m = v.metrics[nt + k];
      e.terms[nt + k] += std::max(0.0, l.upper ? m - l.bound : l.bound - m);
    }
  }
  e.objective = e.failed * spec.failed_run_cost;
  for (size_t k = 0; k < nt + nl; ++k) {
    if (ok == 0) {
      e.terms[k] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (k >= nt || !spec.terms[k].max_reduce) e.terms[k] /= ok;
    e.objective += (k < nt ? spec.terms[k].weight : spec.limits[k - nt].weight) * e.terms[k];
  }
  return e;
}

// Removes what an evaluation run wrote beside its metrics (the series, the model, pictures).
void Prune(const SweepFolder& f, const SweepTask& t) {
  static const std::set<std::string> keep = {"metrics.json",           "task.json",
                                             "failure.json",           "run.log",
                                             "scenario.resolved.json", ".forcebench.lock"};
  std::error_code ec;
  for (const auto& de : fs::directory_iterator(f.TaskDir(t), ec))
    if (!keep.count(de.path().filename().string())) fs::remove_all(de.path(), ec);
}

// Runs the candidates on the runs of one set, all in one batch on the pool. Returns false when
// the pool was stopped.
bool EvaluateBatch(const TuneSpec& spec, const TuneOptions& opt, const SweepFolder& f,
                   const std::vector<RunRef>& runs, const std::vector<std::vector<double>>& xs,
                   std::vector<Evaluation>* out) {
  std::vector<std::vector<SweepTask>> per(xs.size());
  std::vector<std::string> invalid(xs.size());
  std::vector<SweepTask> all;
  std::set<std::string> names;
  for (size_t c = 0; c < xs.size(); ++c) {
    for (const RunRef& r : runs) {
      try {
        per[c].push_back(MakeTask(spec, r, xs[c]));
      } catch (const InputError& e) {
        invalid[c] = e.what();
        break;
      }
    }
    if (!invalid[c].empty()) continue;
    for (const SweepTask& t : per[c])
      if (names.insert(t.name).second) {
        all.push_back(t);
        all.back().index = static_cast<int>(all.size()) - 1;
      }
  }
  PoolOptions po;
  po.jobs = opt.jobs;
  po.quiet = true;
  po.stop = opt.stop;
  if (!all.empty()) {
    const PoolReport rep = RunLocalPool(f, all, po);
    if (rep.stopped) return false;
  }
  if (!spec.keep_series)
    for (const SweepTask& t : all) Prune(f, t);
  out->clear();
  for (size_t c = 0; c < xs.size(); ++c) {
    if (!invalid[c].empty()) {
      Evaluation e;
      e.x = xs[c];
      e.invalid = invalid[c];
      e.failed = static_cast<int>(runs.size());
      e.objective = e.failed * spec.failed_run_cost;
      e.terms.assign(spec.terms.size() + spec.limits.size(),
                     std::numeric_limits<double>::quiet_NaN());
      e.runs.resize(runs.size());
      for (RunValues& v : e.runs) v.outcome = "invalid";
      out->push_back(std::move(e));
    } else {
      out->push_back(Score(spec, f, per[c], xs[c]));
    }
  }
  return true;
}

nlopt::algorithm Algorithm(const std::string& name) {
  static const std::map<std::string, nlopt::algorithm> m = {{"LN_SBPLX", nlopt::LN_SBPLX},
                                                            {"LN_BOBYQA", nlopt::LN_BOBYQA},
                                                            {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD},
                                                            {"LN_COBYLA", nlopt::LN_COBYLA},
                                                            {"GN_DIRECT_L", nlopt::GN_DIRECT_L},
                                                            {"GN_CRS2_LM", nlopt::GN_CRS2_LM},
                                                            {"GN_ISRES", nlopt::GN_ISRES}};
  return m.at(name);
}

// The optimisers, one thread each, run in lock step: each asks for one candidate at a time;
// the batch holds every live optimiser's candidate. Only one optimiser runs NLopt code at a
// time (in start order), so NLopt's random numbers, whatever their thread model, come out the
// same on every run.
class LockStep {
 public:
  explicit LockStep(int n) : pending_(n), has_pending_(n, false), done_(n, false), value_(n, 0) {}

  // In optimiser k's thread: asks for the objective at u; blocks until the batch is scored.
  double Ask(int k, const std::vector<double>& u) {
    std::unique_lock<std::mutex> l(m_);
    pending_[k] = u;
    has_pending_[k] = true;
    turn_ = -1;
    cv_.notify_all();
    cv_.wait(l, [&] { return turn_ == k || abort_; });
    if (abort_) throw nlopt::forced_stop();
    return value_[k];
  }
  void Done(int k) {
    std::lock_guard<std::mutex> l(m_);
    done_[k] = true;
    turn_ = -1;
    cv_.notify_all();
  }
  // In the main thread: lets optimiser k run until it asks again or finishes.
  void Resume(int k, double value) {
    std::unique_lock<std::mutex> l(m_);
    value_[k] = value;
    has_pending_[k] = false;
    turn_ = k;
    cv_.notify_all();
    cv_.wait(l, [&] { return turn_ != k; });
  }
  // Waits for thread k's first request (or its end) after it was started.
  void WaitFirst(int k) {
    std::unique_lock<std::mutex> l(m_);
    cv_.wait(l, [&] { return has_pending_[k] || done_[k]; });
  }
  bool Pending(int k) {
    std::lock_guard<std::mutex> l(m_);
    return has_pending_[k] && !done_[k];
  }
  std::vector<double> Candidate(int k) {
    std::lock_guard<std::mutex> l(m_);
    return pending_[k];
  }
  void Abort() {
    std::lock_guard<std::mutex> l(m_);
    abort_ = true;
    cv_.notify_all();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<std::vector<double>> pending_;
  std::vector<bool> has_pending_, done_;
  std::vector<double> value_;
  int turn_ = -1;
  bool abort_ = false;
};

ordered_json SetJson(const TuneSpec& spec, const std::vector<RunRef>& runs, const Evaluation& e) {
  ordered_json j;
  j["objective"] = e.objective;
  j["failed_runs"] = e.failed;
  if (!e.invalid.empty()) j["invalid"] = e.invalid;
  ordered_json rs = ordered_json::object();
  for (size_t r = 0; r < runs.size() && r < e.runs.size(); ++r) {
    ordered_json v;
    v["outcome"] = e.runs[r].outcome;
    size_t k = 0;
    for (const TuneTerm& t : spec.terms) {
      const double m = e.runs[r].metrics.empty() ? NAN : e.runs[r].metrics[k++];
      v[t.pointer] = std::isfinite(m) ? ordered_json(m) : ordered_json();
    }
    for (const TuneLimit& l : spec.limits) {
      const double m = e.runs[r].metrics.empty() ? NAN : e.runs[r].metrics[k++];
      v[l.pointer] = std::isfinite(m) ? ordered_json(m) : ordered_json();
    }
    rs[runs[r].name] = v;
  }
  j["runs"] = rs;
  return j;
}

ordered_json Values(const TuneSpec& spec, const std::vector<double>& x) {
  ordered_json j;
  for (size_t i = 0; i < x.size(); ++i) j[spec.parameters[i].name] = x[i];
  return j;
}

std::string ValuesText(const TuneSpec& spec, const std::vector<double>& x) {
  std::string s;
  for (size_t i = 0; i < x.size(); ++i)
    s += (i ? ", " : "") + spec.parameters[i].name + " = " + Short(x[i]);
  return s;
}

std::string ObjectiveText(const TuneSpec& spec) {
  std::string s;
  for (const TuneTerm& t : spec.terms)
    s += (s.empty() ? "" : " + ") + Short(t.weight) + " " + (t.max_reduce ? "max" : "mean") + "(" +
         t.pointer + ")";
  for (const TuneLimit& l : spec.limits)
    s += (s.empty() ? "" : " + ") + Short(l.weight) + " mean(max(0, " +
         (l.upper ? l.pointer + " - " + Short(l.bound) : Short(l.bound) + " - " + l.pointer) + "))";
  return s + " + " + Short(spec.failed_run_cost) + " per failed run";
}

std::string RunNames(const std::vector<RunRef>& runs) {
  std::string s;
  for (const RunRef& r : runs) s += (s.empty() ? "" : ", ") + r.name;
  return s;
}

}  // namespace

TuneOutcome RunTune(const TuneSpec& spec, const TuneOptions& opt) {
  const auto t0 = Clock::now();
  if (opt.jobs < 1)
    throw InputError("-j: expected at least 1 worker, got " + std::to_string(opt.jobs));
  // The problem, checked before anything runs.
  std::vector<ordered_json> controllers;
  const std::vector<RunRef> train = LoadSet(spec, spec.training, "training", &controllers);
  const std::vector<RunRef> valid = LoadSet(spec, spec.validation, "validation", nullptr);
  ordered_json base = controllers.at(0);
  for (size_t i = 1; i < controllers.size(); ++i) {
    ordered_json a = base, b = controllers[i];
    for (const TuneParameter& p : spec.parameters) a.erase(p.name), b.erase(p.name);
    if (a != b)
      throw InputError(spec.source + ": /training: the runs " + train[0].name + " and " +
                       train[i].name +
                       " differ in controller keys that are not tuned; a preset needs one set "
                       "(" +
                       a.dump() + " vs " + b.dump() + ")");
  }
  const size_t n = spec.parameters.size();
  std::vector<double> x0(n), lo(n), hi(n);
  for (size_t i = 0; i < n; ++i) {
    const TuneParameter& p = spec.parameters[i];
    const std::string pp = "/parameters/" + std::to_string(i);
    x0[i] = p.has_start ? p.start : base[p.name].get<double>();
    if (x0[i] < p.low || x0[i] > p.high)
      throw InputError(spec.source + ": " + pp + ": the start " + Short(x0[i]) + " (from run " +
                       train[0].name + ") lies outside [" + Short(p.low) + ", " + Short(p.high) +
                       "]; widen the bounds or give a start");
    lo[i] = p.low;
    hi[i] = p.high;
  }
  for (const auto* x : {&x0, &lo, &hi})
    for (const std::vector<RunRef>* set : {&train, &valid})
      for (const RunRef& r : *set) {
        try {
          (void)MakeTask(spec, r, *x);
        } catch (const InputError& e) {
          throw InputError(spec.source + ": /parameters: " +
                           (x == &x0   ? "the start "
                            : x == &lo ? "the lower bounds "
                                       : "the upper bounds ") +
                           "(" + ValuesText(spec, *x) + ") do not fit run " + r.name + ": " +
                           e.what());
        }
      }

  if (opt.out.empty()) throw InputError("--out: the output folder name is empty");
  const SweepFolder f{opt.out + "/" + spec.name};
  TuneOutcome out;
  out.folder = f.root;
  out.start = x0;
  out.training_runs = static_cast<int>(train.size());
  out.validation_runs = static_cast<int>(valid.size());
  if (opt.check_only) return out;
  if (opt.stop != nullptr && opt.stop->load()) {
    out.stopped = true;  // a signal during the set-up
    return out;
  }
  std::error_code ec;
  fs::create_directories(f.Path("logs"), ec);
  fs::create_directories(f.Runs(), ec);
  if (ec) throw InputError(f.root + ": cannot create the tune folder: " + ec.message());
  // A result of an earlier tuning must not stand beside this one's evaluations.
  for (const char* stale : {"tune.json", "preset.json"}) fs::remove(f.Path(stale), ec);

  std::string csv = "evaluation,start,batch";
  for (const TuneParameter& p : spec.parameters) csv += "," + p.name;
  csv += ",objective,failed_runs";
  for (size_t k = 0; k < spec.terms.size(); ++k) csv += ",term" + std::to_string(k);
  for (size_t k = 0; k < spec.limits.size(); ++k) csv += ",limit" + std::to_string(k);
  csv += ",note\n";
  auto log_row = [&](const Evaluation& e, int start, int batch) {
    csv += std::to_string(out.evaluations++) + "," + std::to_string(start) + "," +
           std::to_string(batch);
    for (double v : e.x) csv += "," + Num(v);
    csv += "," + Num(e.objective) + "," + std::to_string(e.failed);
    for (double v : e.terms) csv += "," + Num(v);
    csv += "," + std::string(e.invalid.empty() ? "" : "invalid candidate") + "\n";
  };
  auto progress = [&](const std::string& line) {
    if (opt.quiet) return;
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    std::fprintf(stderr, "tune %s: %s [%.1f s]\n", spec.name.c_str(), line.c_str(), s);
  };

  // Batch 0: the start on the training runs, the reference the result is measured against.
  std::vector<Evaluation> ev;
  if (!EvaluateBatch(spec, opt, f, train, {x0}, &ev)) {
    out.stopped = true;
    return out;
  }
  Evaluation start_eval = ev[0], best_eval = ev[0];
  int best_start = -1;
  log_row(ev[0], -1, 0);
  WriteFileAtomic(f.Path("evaluations.csv"), csv);
  progress("batch 0: the start (" + ValuesText(spec, x0) + "): J = " + Short(ev[0].objective) +
           (ev[0].failed ? ", " + std::to_string(ev[0].failed) + " runs failed" : ""));

  // The starts: start 0 at x0, the others drawn uniformly in the scaled box.
  const int K = spec.starts;
  std::vector<std::vector<double>> u0(K, std::vector<double>(n));
  RngStream rng(spec.seed, "tune-starts");
  for (int k = 0; k < K; ++k)
    for (size_t i = 0; i < n; ++i)
      u0[k][i] =
          k == 0 ? std::min(1.0, std::max(0.0, ToUnit(spec.parameters[i], x0[i]))) : rng.Uniform();
  LockStep ls(K);
  std::vector<std::thread> threads;
  std::vector<std::string> ends(K);
  auto to_x = [&](const std::vector<double>& u) {
    if (u == u0[0]) return x0;  // the start exactly, not its image through the scaling
    std::vector<double> x(n);
    for (size_t i = 0; i < n; ++i) x[i] = FromUnit(spec.parameters[i], u[i]);
    return x;
  };
  for (int k = 0; k < K; ++k) {
    threads.emplace_back([&, k] {
      std::string end;
      try {
        nlopt::srand(spec.seed + static_cast<unsigned long>(k));
        nlopt::opt o(Algorithm(spec.algorithm), static_cast<unsigned>(n));
        o.set_lower_bounds(std::vector<double>(n, 0.0));
        o.set_upper_bounds(std::vector<double>(n, 1.0));
        o.set_maxeval(spec.max_evaluations);
        o.set_xtol_rel(spec.xtol_rel);
        if (spec.algorithm.rfind("LN_", 0) == 0)
          o.set_initial_step(std::vector<double>(n, spec.initial_step));
        using Fn = std::function<double(const std::vector<double>&)>;
        Fn fn = [&](const std::vector<double>& u) { return ls.Ask(k, u); };
        o.set_min_objective(
            [](unsigned m, const double* u, double*, void* data) {
              return (*static_cast<Fn*>(data))(std::vector<double>(u, u + m));
            },
            &fn);
        std::vector<double> u = u0[k];
        double fval = 0;
        const nlopt::result r = o.optimize(u, fval);
        end = r == nlopt::MAXEVAL_REACHED ? "evaluation budget used"
              : r == nlopt::XTOL_REACHED  ? "converged (xtol_rel)"
              : r == nlopt::FTOL_REACHED  ? "converged (ftol)"
                                          : "ended (NLopt result " + std::to_string(r) + ")";
      } catch (const nlopt::forced_stop&) {
        end = "stopped";
      } catch (const nlopt::roundoff_limited&) {
        end = "ended: roundoff-limited";
      } catch (const std::exception& e) {
        end = std::string("ended: ") + e.what();
      }
      ends[k] = end;
      ls.Done(k);
    });
    ls.WaitFirst(k);
  }

  int batch = 0;
  bool stopped = false;
  // An error while the optimisers wait (a result folder that cannot be written) must not leave
  // their threads unjoined.
  try {
    for (;;) {
      std::vector<int> ks;
      std::vector<std::vector<double>> xs;
      for (int k = 0; k < K; ++k)
        if (ls.Pending(k)) {
          ks.push_back(k);
          xs.push_back(to_x(ls.Candidate(k)));
        }
      if (ks.empty()) break;
      ++batch;
      if (!EvaluateBatch(spec, opt, f, train, xs, &ev)) {
        stopped = true;
        break;
      }
      double batch_best = ev[0].objective;
      for (size_t c = 0; c < ks.size(); ++c) {
        log_row(ev[c], ks[c], batch);
        batch_best = std::min(batch_best, ev[c].objective);
        if (ev[c].objective < best_eval.objective) {
          best_eval = ev[c];
          best_start = ks[c];
        }
      }
      WriteFileAtomic(f.Path("evaluations.csv"), csv);
      progress("batch " + std::to_string(batch) + ": " + std::to_string(ks.size()) +
               " candidates, best of batch J = " + Short(batch_best) +
               "; best so far J = " + Short(best_eval.objective) + " (" +
               ValuesText(spec, best_eval.x) + "), start J = " + Short(start_eval.objective));
      for (size_t c = 0; c < ks.size(); ++c) ls.Resume(ks[c], ev[c].objective);
    }
  } catch (...) {
    ls.Abort();
    for (std::thread& t : threads) t.join();
    throw;
  }
  if (stopped) ls.Abort();
  for (std::thread& t : threads) t.join();
  out.batches = batch;
  if (stopped) {
    out.stopped = true;
    return out;
  }

  // The validation set: the start and the result, never seen by the optimiser.
  Evaluation vstart, vbest;
  if (!valid.empty()) {
    progress("validation: the start and the result on " + std::to_string(valid.size()) + " runs");
    std::vector<std::vector<double>> xs = {x0};
    if (best_eval.x != x0) xs.push_back(best_eval.x);
    if (!EvaluateBatch(spec, opt, f, valid, xs, &ev)) {
      out.stopped = true;
      return out;
    }
    vstart = ev[0];
    vbest = ev.back();
    out.has_validation = true;
    out.valid_start = {vstart.objective, vstart.failed};
    out.valid_best = {vbest.objective, vbest.failed};
  }
  out.best = best_eval.x;
  out.train_start = {start_eval.objective, start_eval.failed};
  out.train_best = {best_eval.objective, best_eval.failed};
  out.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();

  // The preset: every numeric key of the training runs' controller, the tuned ones replaced.
  ordered_json values;
  for (const char* key :
       {"m_d_kg", "b_d_N_s_per_m", "k_d_N_per_m", "alpha_per_N", "beta_s_per_N", "U", "sigma_max"})
    if (base.contains(key)) values[key] = base[key];
  for (size_t i = 0; i < n; ++i) values[spec.parameters[i].name] = best_eval.x[i];
  std::string derivation =
      "forcebench tune " + spec.source + " (" + spec.algorithm + ", " +
      std::to_string(spec.starts) + " start(s), at most " + std::to_string(spec.max_evaluations) +
      " evaluations each, seed " + std::to_string(spec.seed) + "; " +
      std::to_string(out.evaluations) + " evaluations; forcebench " + kVersion +
      "). Minimises J = " + ObjectiveText(spec) + " over the training runs " + RunNames(train) +
      (spec.set.empty() ? "" : " with " + json(spec.doc["set"]).dump()) + ". Start " +
      ValuesText(spec, x0) + ": J = " + Short(start_eval.objective) + "; result " +
      ValuesText(spec, best_eval.x) + ": J = " + Short(best_eval.objective) + ".";
  if (out.has_validation)
    derivation += " Validation runs " + RunNames(valid) + ": J = " + Short(vstart.objective) +
                  " at the start, " + Short(vbest.objective) + " at the result.";
  if (!spec.description.empty()) derivation += " " + spec.description;
  ordered_json preset;
  preset["name"] = spec.preset_name;
  preset["controller"] = "dahi";
  preset["mode"] = spec.mode;
  preset["derivation"] = derivation;
  preset["values"] = values;
  WriteFileAtomic(f.Path("preset.json"), preset.dump(2) + "\n");

  ordered_json tj;
  tj["name"] = spec.name;
  tj["tune_file"] = fs::absolute(spec.source).lexically_normal().string();
  tj["forcebench"] = std::string(kVersion) + " " + GitRevision();
  tj["algorithm"] = spec.algorithm;
  tj["seed"] = spec.seed;
  tj["starts"] = spec.starts;
  tj["objective"] = ObjectiveText(spec);
  tj["evaluations"] = out.evaluations;
  tj["batches"] = out.batches;
  ordered_json endj = ordered_json::array();
  for (const std::string& e : ends) endj.push_back(e);
  tj["optimisers"] = endj;
  tj["wall_s"] = out.wall_s;
  tj["jobs"] = opt.jobs;
  tj["start"] = Values(spec, x0);
  tj["result"] = Values(spec, best_eval.x);
  tj["result_from_start"] = best_start;
  tj["improvement"] = start_eval.objective - best_eval.objective;
  tj["training"] = {{"start", SetJson(spec, train, start_eval)},
                    {"result", SetJson(spec, train, best_eval)}};
  if (out.has_validation)
    tj["validation"] = {{"start", SetJson(spec, valid, vstart)},
                        {"result", SetJson(spec, valid, vbest)}};
  tj["preset"] = f.Path("preset.json");
  tj["tune"] = spec.doc;
  WriteFileAtomic(f.Path("tune.json"), tj.dump(2) + "\n");
  return out;
}

}  // namespace fb
