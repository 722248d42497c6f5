// One scenario run: the lock-step loop (SPEC §5) and its result folder (SPEC §8).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/ticks.h"
#include "record/series.h"
#include "scenario/scenario.h"

namespace fb {

enum class Outcome { kCompleted, kDiverged, kInvalidOutput };
const char* OutcomeName(Outcome o);

struct RunOptions {
  std::string out_dir = "results";  // the run writes <out_dir>/<scenario name>/
  bool write = true;                // false: simulate and compute metrics only
  bool frames = false;              // render frames (also when /outputs/frames is true)
  bool video = false;               // frames plus video.mp4 (also when /outputs/video is true)
  // Called now and then with (tick, total ticks); for a progress line.
  std::function<void(Tick, Tick)> progress;
};

struct RunResult {
  std::string name;
  Outcome outcome = Outcome::kCompleted;
  Tick end_tick = 0;   // the last tick recorded
  std::string reason;  // why it did not complete
  Series series;
  nlohmann::ordered_json metrics;
  std::string dir;  // the result folder, when written
  double wall_time_s = 0.0;
  long long frames_written = 0;    // PNG frames in <dir>/frames/
  std::vector<std::string> notes;  // for the user, e.g. why there is no video
};

// Runs s. Setup errors (bad model, unwritable folder) throw InputError; a run that diverges
// returns with outcome kDiverged and its metrics say so.
RunResult RunScenario(const Scenario& s, const RunOptions& opt);

}  // namespace fb
