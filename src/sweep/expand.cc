#include "sweep/expand.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "control/registry.h"
#include "core/errors.h"
#include "core/rng.h"
#include "core/text.h"
#include "runner/run.h"
#include "runner/schema.h"
#include "scenario/json_strict.h"
#include "sweep/hash.h"

namespace fb {
namespace {

using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

json Rounded(const Axis& a, double v) {
  if (a.integer) return json(static_cast<long long>(std::llround(v)));
  return json(v);
}

json Rounded(const Axis& a, const json& v) {
  if (a.integer && v.is_number())
    return json(static_cast<long long>(std::llround(v.get<double>())));
  return v;
}

// One draw of a sample axis from its stream.
json Draw(const Axis& a, RngStream& rng) {
  switch (a.dist) {
    case Distribution::kUniform:
      return Rounded(a, a.low + (a.high - a.low) * rng.Uniform());
    case Distribution::kLogUniform:
      return Rounded(
          a, std::exp(std::log(a.low) + (std::log(a.high) - std::log(a.low)) * rng.Uniform()));
    case Distribution::kNormal: {
      double v = a.mean + a.std * rng.Normal();
      if (a.clip) v = std::min(std::max(v, a.clip_low), a.clip_high);
      return Rounded(a, v);
    }
    case Distribution::kChoice: {
      const size_t n = a.values.size();
      const size_t i = std::min(n - 1, static_cast<size_t>(rng.Uniform() * n));
      return Rounded(a, a.values[i]);
    }
  }
  return json();
}

std::vector<json> Draws(const Axis& a, int n) {
  RngStream rng(a.seed, "sweep-axis");
  std::vector<json> out;
  for (int i = 0; i < n; ++i) out.push_back(Draw(a, rng));
  return out;
}

// Random mode: a values or range axis is sampled uniformly among its points.
std::vector<json> RandomPoints(const Axis& a, int n) {
  if (a.kind == AxisKind::kSample) return Draws(a, n);
  Axis c = a;
  c.dist = Distribution::kChoice;
  c.values = AxisPoints(a);
  return Draws(c, n);
}

std::string ValueText(const json& v) {
  if (v.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.6g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// A scenario name may hold letters, digits, '.', '_' and '-'.
std::string Sanitized(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) c = '_';
  return s;
}

struct BaseRun {
  const SweepBase* base;
  std::string name;
  std::uint64_t seed;
};

std::vector<Scenario> LoadBase(const SweepSpec& spec, size_t bi, const SweepBase& b,
                               const std::vector<Override>& ov,
                               const std::vector<std::string>& only) {
  if (!b.file.empty()) return LoadScenarioFile(b.file, ov, only);
  return LoadScenarioJson(b.inline_scenario,
                          spec.source + ": /base/" + std::to_string(bi) + "/scenario", ov, only);
}

// The sweep's fixed overrides: key frames off (a batch renders no pictures unless the sweep file
// asks, e.g. "set": {"/outputs/key_frames": true}), then the file's own.
std::vector<Override> FixedOverrides(const SweepSpec& spec) {
  std::vector<Override> ov = {{"/outputs/key_frames", false, "the sweep (no key frames)"}};
  ov.insert(ov.end(), spec.set.begin(), spec.set.end());
  return ov;
}

}  // namespace

std::vector<json> AxisPoints(const Axis& a) {
  std::vector<json> out;
  switch (a.kind) {
    case AxisKind::kValues:
      for (const json& v : a.values) out.push_back(Rounded(a, v));
      break;
    case AxisKind::kRange:
      for (int i = 0; i < a.steps; ++i) {
        const double f = a.steps == 1 ? 0.0 : static_cast<double>(i) / (a.steps - 1);
        double v = a.log ? std::exp(std::log(a.from) + f * (std::log(a.to) - std::log(a.from)))
                         : a.from + f * (a.to - a.from);
        if (i == a.steps - 1) v = a.to;  // the end exactly, whatever the rounding
        out.push_back(Rounded(a, v));
      }
      break;
    case AxisKind::kSample:
      out = Draws(a, a.count);
      break;
  }
  return out;
}

std::string TaskIdOf(const ordered_json& resolved) { return HexId(Fnv1a64(resolved.dump())); }

std::vector<SweepTask> ExpandSweep(const SweepSpec& spec, int max_tasks) {
  // The points: one vector of values (one per axis) per point.
  std::vector<std::vector<json>> points;
  bool truncated = false;  // a huge grid is not materialised to be refused
  const size_t na = spec.axes.size();
  if (na == 0) {
    points.push_back({});
  } else if (spec.combine == Combine::kRandom) {
    std::vector<std::vector<json>> cols;
    for (const Axis& a : spec.axes) cols.push_back(RandomPoints(a, spec.samples));
    for (int i = 0; i < spec.samples; ++i) {
      std::vector<json> p;
      for (size_t k = 0; k < na; ++k) p.push_back(cols[k][i]);
      points.push_back(std::move(p));
    }
  } else {
    std::vector<std::vector<json>> cols;
    for (const Axis& a : spec.axes) cols.push_back(AxisPoints(a));
    if (spec.combine == Combine::kZip) {
      for (size_t k = 1; k < na; ++k)
        if (cols[k].size() != cols[0].size())
          throw InputErrorAt(spec.source, "/axes/" + std::to_string(k),
                             "zip needs axes of equal length: axis " + spec.axes[k].name + " has " +
                                 std::to_string(cols[k].size()) + " points, axis " +
                                 spec.axes[0].name + " has " + std::to_string(cols[0].size()));
      for (size_t i = 0; i < cols[0].size(); ++i) {
        std::vector<json> p;
        for (size_t k = 0; k < na; ++k) p.push_back(cols[k][i]);
        points.push_back(std::move(p));
      }
    } else {
      // Cartesian product, the last axis varying fastest.
      size_t total = 1;
      for (const auto& c : cols) total *= c.size();
      for (size_t i = 0; i < total && points.size() <= static_cast<size_t>(max_tasks); ++i) {
        std::vector<json> p(na);
        size_t r = i;
        for (size_t k = na; k-- > 0;) {
          p[k] = cols[k][r % cols[k].size()];
          r /= cols[k].size();
        }
        points.push_back(std::move(p));
      }
      truncated = total > points.size();
    }
  }

  // The base runs, with the fixed overrides applied.
  std::vector<BaseRun> bases;
  for (size_t bi = 0; bi < spec.bases.size(); ++bi) {
    const SweepBase& b = spec.bases[bi];
    const std::size_t before = bases.size();
    for (const Scenario& s : LoadBase(spec, bi, b, FixedOverrides(spec), b.only))
      bases.push_back({&b, s.name, s.seed});
    if (bases.size() == before && !b.only.empty()) {
      const json doc = b.file.empty() ? b.inline_scenario : LoadStrictJsonFile(b.file);
      throw InputErrorAt(spec.source, "/base/" + std::to_string(bi) + "/only",
                         "no run of the base matches these patterns; its runs are: " +
                             NameList(RunNamesOf(doc), 12));
    }
  }
  const long long n = static_cast<long long>(bases.size()) * static_cast<long long>(points.size()) *
                      spec.replicates;
  if (n == 0) throw InputError(spec.source + ": the sweep expands to no task");
  if (n > max_tasks)
    throw InputError(spec.source + ": the sweep expands to " + (truncated ? "more than " : "") +
                     std::to_string(n) + " tasks, more than the limit of " +
                     std::to_string(max_tasks) + "; pass --max-tasks to allow more");

  std::vector<SweepTask> tasks;
  std::set<std::string> names;
  for (const BaseRun& b : bases) {
    const size_t bi = static_cast<size_t>(b.base - spec.bases.data());
    for (size_t pi = 0; pi < points.size(); ++pi) {
      for (int r = 0; r < spec.replicates; ++r) {
        SweepTask t;
        t.index = static_cast<int>(tasks.size());
        t.base = b.name;
        t.replicate = r;
        std::vector<Override> ov = FixedOverrides(spec);
        std::string name = b.name;
        std::string where;
        if (spec.combine == Combine::kRandom) {
          char buf[32];
          std::snprintf(buf, sizeof(buf), "_s%04zu", pi);
          name += buf;
        }
        for (size_t k = 0; k < na; ++k) {
          const Axis& a = spec.axes[k];
          t.axes[a.name] = points[pi][k];
          ov.push_back({a.pointer, points[pi][k], "axis " + a.name});
          if (spec.combine != Combine::kRandom) name += "_" + a.name + ValueText(points[pi][k]);
          where += (where.empty() ? "" : ", ") + a.name + " (" + a.pointer +
                   ") = " + points[pi][k].dump();
        }
        if (spec.replicates > 1) {
          ov.push_back({"/seed", json(b.seed + static_cast<std::uint64_t>(r)),
                        "replicate " + std::to_string(r)});
          name += "_r" + std::to_string(r);
        }
        t.name = Sanitized(name);
        std::vector<Scenario> loaded;
        try {
          loaded = LoadBase(spec, bi, *b.base, ov, {b.name});
        } catch (const InputError& e) {
          // Name the axis whose key the scenario's message points at, else every axis.
          const std::string msg = e.what();
          std::string axis;
          for (size_t k = 0; k < na; ++k)
            if (msg.find(spec.axes[k].pointer + ":") != std::string::npos)
              axis = "axis " + spec.axes[k].name + " (" + spec.axes[k].pointer + ") point " +
                     points[pi][k].dump();
          if (axis.empty()) axis = where.empty() ? "base" : "point " + where;
          throw InputError(spec.source + ": task " + t.name + ": " + axis + ": " + msg);
        }
        ordered_json resolved = loaded.at(0).resolved;
        resolved["name"] = t.name;
        t.scenario =
            LoadScenarioJson(json::parse(resolved.dump()), spec.source + ": task " + t.name)
                .at(0)
                .resolved;
        t.id = TaskIdOf(t.scenario);
        if (!names.insert(t.name).second)
          throw InputError(spec.source + ": task name " + t.name +
                           " repeats: two points of the axes give the same values");
        tasks.push_back(std::move(t));
      }
    }
  }
  return tasks;
}

std::vector<RunEstimate> PrepareEveryTask(const SweepSpec& spec,
                                          const std::vector<SweepTask>& tasks) {
  // Only the controller depends on /control/controller: tasks whose scenarios agree on the
  // rest (a sweep over controller gains) would build the same plant, sensor and reference
  // from the same values, so those are built (and checked) once; the controller is made for
  // every task, and its telemetry columns give the task's own estimate.
  struct Built {
    RunEstimate estimate;
    std::size_t telemetry = 0;
  };
  std::map<std::string, Built> built;
  std::vector<RunEstimate> out;
  out.reserve(tasks.size());
  for (const SweepTask& t : tasks) {
    try {
      const Scenario s = LoadScenarioJson(json::parse(t.scenario.dump()), "task " + t.name).at(0);
      ordered_json rest = t.scenario;
      rest.erase("name");
      rest["control"].erase("controller");
      const std::size_t telemetry = FindController(s.controller.type)
                                        ->make(s.controller.config, s.period_s())
                                        ->TelemetryNames()
                                        .size();
      const auto it = built.find(rest.dump());
      if (it == built.end()) {
        const RunEstimate e = Prepare(s).estimate();
        built.emplace(rest.dump(), Built{e, telemetry});
        out.push_back(e);
      } else {
        const RunEstimate& e = it->second.estimate;
        const std::size_t cols =
            static_cast<std::size_t>(e.cols) - it->second.telemetry + telemetry;
        out.push_back(EstimateRun(s, e.rows, cols));
        CheckRunMemory(s, out.back());
      }
    } catch (const InputError& e) {
      throw InputError(spec.source + ": " + e.what());
    }
  }
  return out;
}

}  // namespace fb
