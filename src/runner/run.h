// One scenario run as three separate steps (docs/concepts/loop.md): Prepare (build and check
// everything, throws on bad input), Simulate (the lock-step loop; its outcome is a value, never
// an exception) and WriteResult (the result folder, metrics.json last). A sweep runner or a CI
// gate calls them in one process; different runs may be prepared and simulated on different
// threads at once (each run owns its model, data, controller and sensor).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/ticks.h"
#include "metrics/force_metrics.h"
#include "metrics/stability.h"
#include "record/key_frames.h"
#include "record/series.h"
#include "scenario/scenario.h"

namespace fb {

// How a run ended: completed, diverged (MuJoCo met a bad state), invalid output (a non-finite
// command) or interrupted (a stop request).
enum class Outcome { kCompleted, kDiverged, kInvalidOutput, kInterrupted };
// The outcome's name in metrics.json: "completed", "diverged", "invalid_output", "interrupted".
const char* OutcomeName(Outcome o);

// How Simulate and RunScenario run: where the result goes, pictures, progress and stopping.
struct RunOptions {
  std::string out_dir = "results";  // the run writes <out_dir>/<scenario name>/
  bool write = true;                // false: simulate and compute metrics only
  bool frames = false;              // render frames (also when /outputs/frames is true)
  bool video = false;               // frames plus video.mp4 (also when /outputs/video is true)
  // Key frames (when /outputs/key_frames is true, rendering is built in and opt.write): false
  // turns them off for this call (forcebench run --no-key-frames).
  bool key_frames = true;
  // Called now and then with (tick, total ticks); for a progress line.
  std::function<void(Tick, Tick)> progress;
  // Called once everything of the run is set up, right before its first tick: what is said
  // here follows every error the run's set-up can raise.
  std::function<void()> before_first_tick;
  // When set and it becomes true, the run stops at the next tick boundary with outcome
  // kInterrupted (e.g. from a signal handler).
  const std::atomic<bool>* stop = nullptr;
};

// What a run needs, estimated by Prepare before anything runs, so that a run that cannot fit is
// refused before anything is written. The series' values are
// kept in memory whole (the metrics read them after the run); its CSV text is formatted into
// timeseries.csv through a bounded buffer (Series::kCsvBufferBytes), never held whole.
struct RunEstimate {
  long long rows = 0;             // one per control tick
  long long cols = 0;             // base columns, controller telemetry, plant extras
  double series_bytes = 0.0;      // rows x cols x 8
  double csv_bytes = 0.0;         // timeseries.csv (kCsvBytesPerValue a value)
  bool scenario_frames = false;   // the scenario's /outputs asks for frames (or a video)
  long long frames = 0;           // PNG frames, when the run renders them
  double frames_bytes = 0.0;      // frames x width x height x kPngBytesPerPixel
  double key_frames_bytes = 0.0;  // key frames and contact sheet, when /outputs/key_frames
  double MemoryBytes() const { return series_bytes; }
  // What the result folder will hold: the series, the small files and, with frames, the PNGs.
  double DiskBytes(bool with_frames) const;
  // "timeseries.csv about 1.2 GB, 900 frames about 250 MB"
  std::string DiskDetail(bool with_frames) const;
};

// Estimates on the safe side of what the shipped suites write: bytes of a CSV value with its
// separator, and bytes a pixel of a PNG frame.
constexpr double kCsvBytesPerValue = 14.0;
constexpr double kPngBytesPerPixel = 0.25;
// Bytes besides the series: metrics.json, model.xml, scenario.resolved.json, run.log.
constexpr double kSmallFilesBytes = 1.0e6;

// The most one run's series values may take in memory: 4 GiB, or half the machine's physical
// memory when that is less. Prepare refuses a run beyond it.
double SeriesMemoryLimitBytes();

// Statistics of one telemetry column over the metric windows.
struct TelemetryStats {
  std::string name;  // column name, e.g. "sigma"
  SeriesStats approach, contact, tracking;
};

// CPU time of the calling thread [s] (CLOCK_THREAD_CPUTIME_ID).
double ThreadCpuSeconds();

// Wall-clock facts of a run; they differ between two runs of the same scenario and are kept
// apart from everything else (metrics.json's "timing" block).
struct RunTiming {
  double wall_time_s = 0.0;  // the simulation loop
  double cpu_time_s = 0.0;   // the simulation loop's CPU time on its thread
  long long physics_steps = 0;
  double steps_per_second = 0.0;
  double real_time_factor = 0.0;  // simulated seconds per wall second
};

// The typed record of one simulated run. Every field is deterministic for a given scenario,
// seed and binary, except timing (and the frame timing inside metrics["timing"]).
struct RunResult {
  std::string name;  // the scenario's run name
  Outcome outcome = Outcome::kCompleted;
  Tick end_tick = 0;                         // the last tick recorded
  std::string reason;                        // why it did not complete
  ForceMetrics force_true;                   // metrics of the true contact force
  ForceMetrics force_measured;               // metrics of the force the sensor model reports
  Stability stability;                       // of the true force
  std::vector<TelemetryStats> telemetry;     // per telemetry column of the controller
  std::vector<std::string> mujoco_warnings;  // MuJoCo warnings of this run only
  RunTiming timing;
  Series series;                   // one row per tick (timeseries.csv)
  std::string model_xml;           // the MJCF as simulated
  nlohmann::ordered_json metrics;  // metrics.json
  std::string dir;                 // the result folder, once written
  long long frames_written = 0;    // PNG frames in <dir>/frames/
  // Key frames: status "written", "off" (not asked for), "unavailable" (a build without
  // rendering, or its module cannot be opened; reason says which) or "failed" (reason says
  // why; the run itself stands).
  KeyFrames key_frames;
  std::string key_frames_status = "off";
  std::string key_frames_reason;
  std::vector<std::string> notes;  // for the user, e.g. why there is no video
};

class PreparedRunImpl;
class Plant;

// A scenario whose plant, controller and sensor are built and checked: reachability of the
// arm's path, model files and names, frame settings. Movable, not copyable; simulated once.
class PreparedRun {
 public:
  PreparedRun(PreparedRun&&) noexcept;
  PreparedRun& operator=(PreparedRun&&) noexcept;
  ~PreparedRun();

  // The scenario it was prepared from.
  const Scenario& scenario() const;
  // What the run needs (rows, columns, bytes), as Prepare estimated it.
  const RunEstimate& estimate() const;
  // The plant built for the run, for instruments (forcebench bench).
  Plant& plant();

 private:
  friend PreparedRun Prepare(const Scenario& s);
  friend RunResult Simulate(PreparedRun& p, const RunOptions& opt);
  explicit PreparedRun(std::unique_ptr<PreparedRunImpl> impl);
  std::unique_ptr<PreparedRunImpl> impl_;
};

// Builds everything the run needs. Throws InputError (naming the scenario file and the JSON
// pointer) when the scenario cannot run: a missing model, an unreachable path, bad frames, a
// series beyond SeriesMemoryLimitBytes() (the message gives the estimate).
PreparedRun Prepare(const Scenario& s);

// Prepare's estimate of what s needs with a series of cols columns and ticks rows, for a caller
// that knows them without building the plant again (a sweep's tasks that differ only in their
// controller).
RunEstimate EstimateRun(const Scenario& s, Tick ticks, std::size_t cols);
// Throws InputError (naming s, /task/duration_s, the estimate and the limit) when e's series
// cannot be held in memory.
void CheckRunMemory(const Scenario& s, const RunEstimate& e);

// Runs the lock-step loop once. A run that diverges, is interrupted or produces a non-finite
// command returns with that outcome. Frames, when asked for, go to
// <opt.out_dir>/<name>/frames/ (opt.write must then be true). Throws InputError only for
// output problems (an unwritable frames folder); a PreparedRun is simulated at most once.
RunResult Simulate(PreparedRun& p, const RunOptions& opt);

// Writes <out_dir>/<name>/: scenario.resolved.json, model.xml, timeseries.csv, run.log, the key
// frames (key_frames/<moment>.png, contact_sheet.png; stale ones removed when there are none)
// and, last, metrics.json. Throws InputError naming the folder when it cannot be written.
void WriteResult(const Scenario& s, RunResult& r, const std::string& out_dir);

// Prepare, Simulate and (when opt.write) WriteResult in one call.
RunResult RunScenario(const Scenario& s, const RunOptions& opt);

}  // namespace fb
