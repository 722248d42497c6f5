#include "runner/bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/build_info.h"
#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_guard.h"
#include "plant/mujoco/mujoco_plant.h"
#include "runner/run.h"

namespace fb {

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

std::vector<double> Cpu(const std::vector<LoopTime>& t) {
  std::vector<double> v;
  for (const LoopTime& x : t) v.push_back(x.cpu_s);
  return v;
}

MujocoPlant& MujocoPlantOf(PreparedRun& p) {
  auto* mp = dynamic_cast<MujocoPlant*>(&p.plant());
  if (!mp) throw std::logic_error("forcebench bench needs a MuJoCo plant");
  return *mp;
}

// The harness's loop on p, nothing written.
RunResult HarnessRound(PreparedRun& p, std::vector<mjtNum>* records) {
  const Scenario& s = p.scenario();
  MujocoPlant& plant = MujocoPlantOf(p);
  plant.RecordSteps(records);
  RunOptions opt;
  opt.write = false;
  opt.key_frames = false;
  RunResult r = Simulate(p, opt);
  plant.RecordSteps(nullptr);
  if (r.outcome != Outcome::kCompleted)
    throw BenchRunFailed(s.name + ": the run did not complete (" +
                         std::string(OutcomeName(r.outcome)) + ": " + r.reason +
                         "); forcebench bench times completed runs only");
  return r;
}

// The initial state the harness starts from, in a new mjData of p's model.
mjData* StartState(PreparedRun& p) {
  MujocoPlant& plant = MujocoPlantOf(p);
  plant.Reset();
  mjData* d = MakeData(plant.model(), plant.ModelName());
  mj_copyData(d, plant.model(), plant.data());
  return d;
}

std::string PlantText(const Scenario& s) { return s.plant.type + " + " + s.workpiece.type; }

std::string ReadFirstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

nlohmann::ordered_json Caches() {
  nlohmann::ordered_json caches = nlohmann::ordered_json::array();
  for (int i = 0; i < 8; ++i) {
    const std::string dir = "/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(i) + "/";
    const std::string type = ReadFirstLine(dir + "type"), size = ReadFirstLine(dir + "size");
    if (type.empty() || size.empty()) break;
    long long bytes = std::atoll(size.c_str());
    if (size.back() == 'K') bytes *= 1024;
    if (size.back() == 'M') bytes *= 1024 * 1024;
    // shared_cpu_list: "0-1" or "0,2": count the CPUs.
    const std::string shared = ReadFirstLine(dir + "shared_cpu_list");
    int sharing = 0;
    for (std::size_t at = 0; at < shared.size();) {
      const std::size_t end = std::min(shared.find(',', at), shared.size());
      const std::string part = shared.substr(at, end - at);
      const std::size_t dash = part.find('-');
      sharing += dash == std::string::npos
                     ? 1
                     : std::atoi(part.c_str() + dash + 1) - std::atoi(part.c_str()) + 1;
      at = end + 1;
    }
    nlohmann::ordered_json c;
    c["type"] = type;
    c["level"] = std::atoi(ReadFirstLine(dir + "level").c_str());
    c["size"] = bytes;
    c["num_sharing"] = sharing;
    caches.push_back(c);
  }
  return caches;
}

nlohmann::ordered_json Context(const BenchOptions& o) {
  nlohmann::ordered_json c;
  char date[64] = "";
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%S%z", &tm);
  c["date"] = date;
  char host[256] = "";
  gethostname(host, sizeof(host) - 1);
  c["host_name"] = host;
  char exe[4096] = "";
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  c["executable"] = n > 0 ? std::string(exe, static_cast<std::size_t>(n)) : std::string();
  c["num_cpus"] = std::thread::hardware_concurrency();
  double mhz = 0.0;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("cpu MHz", 0) == 0) {
      mhz = std::atof(line.c_str() + line.find(':') + 1);
      break;
    }
  c["mhz_per_cpu"] = static_cast<long long>(std::lround(mhz));
  const std::string governor =
      ReadFirstLine("/sys/devices/system/cpu/cpu0/cpufreq/scaling_governor");
  c["cpu_scaling_enabled"] = !governor.empty() && governor != "performance";
  c["caches"] = Caches();
  double load[3] = {0, 0, 0};
  const int got = getloadavg(load, 3);
  c["load_avg"] = got == 3 ? nlohmann::ordered_json{load[0], load[1], load[2]}
                           : nlohmann::ordered_json::array();
  std::string build = kBuildType;
  std::transform(build.begin(), build.end(), build.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  c["library_build_type"] = build;
  c["forcebench_version"] = kVersion;
  c["git_revision"] = GitRevision();
  c["mujoco_version"] = MujocoVersionText();
  c["rounds"] = o.rounds;
  c["ratio"] = "harness / raw CPU time of the loop, per interleaved round";
  return c;
}

nlohmann::ordered_json Entry(const BenchRun& b, const std::string& which, int family,
                             const std::string& run_type) {
  nlohmann::ordered_json e;
  e["name"] = b.name + "/" + which;
  e["family_index"] = family;
  e["per_family_instance_index"] = 0;
  e["run_name"] = b.name + "/" + which;
  e["run_type"] = run_type;
  e["repetitions"] = static_cast<int>(b.harness.size());
  return e;
}

void Times(nlohmann::ordered_json* e, const BenchRun& b, double wall_s, double cpu_s) {
  (*e)["real_time"] = 1e3 * wall_s;
  (*e)["cpu_time"] = 1e3 * cpu_s;
  (*e)["time_unit"] = "ms";
  (*e)["steps_per_second"] = cpu_s > 0 ? static_cast<double>(b.steps) / cpu_s : 0.0;
  (*e)["real_time_factor"] = cpu_s > 0 ? b.sim_s / cpu_s : 0.0;
}

}  // namespace

std::vector<double> BenchRun::Ratios() const {
  std::vector<double> r;
  for (std::size_t i = 0; i < harness.size() && i < raw.size(); ++i)
    r.push_back(raw[i].cpu_s > 0 ? harness[i].cpu_s / raw[i].cpu_s : std::nan(""));
  return r;
}
double BenchRun::RatioMin() const {
  const std::vector<double> r = Ratios();
  return r.empty() ? std::nan("") : *std::min_element(r.begin(), r.end());
}
double BenchRun::RatioMedian() const { return Median(Ratios()); }
double BenchRun::HarnessMedianCpu_s() const { return Median(Cpu(harness)); }
double BenchRun::RawMedianCpu_s() const { return Median(Cpu(raw)); }

LoopTime RawLoop(const mjModel* m, const mjData* start, const StepInputs& layout,
                 const std::vector<mjtNum>& records, std::vector<mjtNum>* qpos) {
  const int size = layout.size();
  const long long steps = static_cast<long long>(records.size()) / size;
  mjModel* mc = nullptr;
  CallMujoco("bench: mj_copyModel", [m, &mc] { mc = mj_copyModel(nullptr, m); });
  std::unique_ptr<mjModel, MjModelDeleter> copy(mc);
  std::unique_ptr<mjData, MjDataDeleter> d(MakeData(mc, "bench"));
  mjData* dd = d.get();
  mj_copyData(dd, mc, start);
  const mjtNum* rec = records.data();
  const StepInputs* in = &layout;
  LoopTime t;
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = ThreadCpuSeconds();
  CallMujoco("bench: the raw mj_step loop", [mc, dd, rec, in, size, steps] {
    for (long long i = 0; i < steps; ++i) {
      in->Apply(rec + i * size, mc, dd);
      mj_step(mc, dd);
    }
  });
  t.cpu_s = ThreadCpuSeconds() - cpu0;
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (qpos) qpos->assign(dd->qpos, dd->qpos + m->nq);
  return t;
}

BenchRun BenchScenario(const Scenario& s, const BenchOptions& o) {
  BenchRun b;
  b.name = s.name;
  b.plant = PlantText(s);
  // The recording round (untimed): the ctrl at every step, the final state to replay against.
  std::vector<mjtNum> records;
  PreparedRun rec = Prepare(s);
  const RunResult first = HarnessRound(rec, &records);
  const StepInputs layout = MujocoPlantOf(rec).RecordedInputs();
  b.steps = first.timing.physics_steps;
  b.sim_s = static_cast<double>(first.series.rows()) * s.period_s();
  {
    const mjModel* m = MujocoPlantOf(rec).model();
    const std::vector<mjtNum> end(MujocoPlantOf(rec).data()->qpos,
                                  MujocoPlantOf(rec).data()->qpos + m->nq);
    std::unique_ptr<mjData, MjDataDeleter> start(StartState(rec));
    std::vector<mjtNum> replayed;
    RawLoop(m, start.get(), layout, records, &replayed);
    for (int i = 0; i < m->nq; ++i)
      b.replay_max_abs_dqpos = std::max(b.replay_max_abs_dqpos, std::fabs(replayed[i] - end[i]));
  }
  // Timed rounds, alternating which loop goes first.
  for (int round = 0; round < o.rounds; ++round) {
    PreparedRun p = Prepare(s);
    LoopTime harness, raw;
    auto run_raw = [&] {
      std::unique_ptr<mjData, MjDataDeleter> start(StartState(p));
      raw = RawLoop(MujocoPlantOf(p).model(), start.get(), layout, records);
    };
    if (round % 2) run_raw();
    const RunResult r = HarnessRound(p, nullptr);
    harness = {r.timing.wall_time_s, r.timing.cpu_time_s};
    if (round % 2 == 0) run_raw();
    b.harness.push_back(harness);
    b.raw.push_back(raw);
  }
  return b;
}

nlohmann::ordered_json BenchJson(const std::vector<BenchRun>& runs, const BenchOptions& o) {
  nlohmann::ordered_json doc;
  doc["context"] = Context(o);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  int family = 0;
  for (const BenchRun& b : runs) {
    for (const std::string which : {"harness", "raw"}) {
      const std::vector<LoopTime>& t = which == "harness" ? b.harness : b.raw;
      for (std::size_t r = 0; r < t.size(); ++r) {
        nlohmann::ordered_json e = Entry(b, which, family, "iteration");
        e["repetition_index"] = static_cast<int>(r);
        e["threads"] = 1;
        e["iterations"] = 1;
        Times(&e, b, t[r].wall_s, t[r].cpu_s);
        list.push_back(e);
      }
      std::vector<double> wall;
      for (const LoopTime& x : t) wall.push_back(x.wall_s);
      const std::vector<double> cpu = Cpu(t);
      for (const std::string agg : {"median", "min"}) {
        nlohmann::ordered_json e = Entry(b, which, family, "aggregate");
        e["name"] = b.name + "/" + which + "_" + agg;
        e["threads"] = 1;
        e["aggregate_name"] = agg;
        e["aggregate_unit"] = "time";
        e["iterations"] = static_cast<int>(t.size());
        if (agg == "median")
          Times(&e, b, Median(wall), Median(cpu));
        else
          Times(&e, b, *std::min_element(wall.begin(), wall.end()),
                *std::min_element(cpu.begin(), cpu.end()));
        list.push_back(e);
      }
      ++family;
    }
    nlohmann::ordered_json e = Entry(b, "ratio", family++, "aggregate");
    e["threads"] = 1;
    e["aggregate_name"] = "ratio";
    e["aggregate_unit"] = "ratio";
    e["iterations"] = static_cast<int>(b.harness.size());
    // The median ratio in the time fields, as Google Benchmark writes its non-time aggregates
    // (in the family's time_unit): tools that compare two runs' files (compare.py) read these.
    std::vector<double> wall_ratios;
    for (std::size_t i = 0; i < b.harness.size() && i < b.raw.size(); ++i)
      wall_ratios.push_back(b.raw[i].wall_s > 0 ? b.harness[i].wall_s / b.raw[i].wall_s
                                                : std::nan(""));
    e["real_time"] = Median(wall_ratios);
    e["cpu_time"] = b.RatioMedian();
    e["time_unit"] = "ms";
    e["plant"] = b.plant;
    e["simulated_s"] = b.sim_s;
    e["physics_steps"] = b.steps;
    e["ratio_min"] = b.RatioMin();
    e["ratio_median"] = b.RatioMedian();
    e["ratios"] = b.Ratios();
    e["peak_rss_mb"] = b.peak_rss_mb;
    e["replay_max_abs_dqpos"] = b.replay_max_abs_dqpos;
    list.push_back(e);
  }
  doc["benchmarks"] = list;
  return doc;
}

std::string BenchTable(const std::vector<BenchRun>& runs) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof(line), "%-28s %-18s %6s %8s %14s %9s %14s %11s %8s %9s\n", "run",
                "plant", "sim s", "steps", "harness/raw", "", "harness st/s", "raw st/s", "RTF",
                "peak RSS");
  out += line;
  std::snprintf(line, sizeof(line), "%-28s %-18s %6s %8s %14s %9s %14s %11s %8s %9s\n", "", "", "",
                "", "min", "median", "(median)", "(median)", "harness", "MB");
  out += line;
  for (const BenchRun& b : runs) {
    const double h = b.HarnessMedianCpu_s(), r = b.RawMedianCpu_s();
    char rss[32] = "-";
    if (b.peak_rss_mb >= 0) std::snprintf(rss, sizeof(rss), "%.1f", b.peak_rss_mb);
    std::snprintf(line, sizeof(line),
                  "%-28s %-18s %6.1f %8lld %14.4f %9.4f %14.0f %11.0f %8.1f %9s\n", b.name.c_str(),
                  b.plant.c_str(), b.sim_s, b.steps, b.RatioMin(), b.RatioMedian(),
                  h > 0 ? static_cast<double>(b.steps) / h : 0.0,
                  r > 0 ? static_cast<double>(b.steps) / r : 0.0, h > 0 ? b.sim_s / h : 0.0, rss);
    out += line;
  }
  return out;
}

}  // namespace fb
