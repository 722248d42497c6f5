#include <filesystem>
#include <sstream>

#include "core/errors.h"
#include "record/result_folder.h"
#include "runner/run.h"

namespace fb {
namespace {

std::string RunLog(const Scenario& s, const RunResult& r) {
  std::ostringstream os;
  os << "scenario " << s.name << " (from " << s.source << ")\n"
     << "seed " << s.seed << ", period " << s.period_s() << " s, timestep " << s.timestep_s()
     << " s, " << ExactRatio(s.period_s(), s.timestep_s()) << " substeps per tick\n"
     << "outcome " << OutcomeName(r.outcome) << " at tick " << r.end_tick;
  if (!r.reason.empty()) os << ": " << r.reason;
  os << "\nwall time " << r.timing.wall_time_s << " s\n";
  if (r.frames_written > 0) os << "frames written: " << r.frames_written << "\n";
  os << "key frames: " << r.key_frames_status;
  if (!r.key_frames_reason.empty()) os << " (" << r.key_frames_reason << ")";
  os << "\n";
  for (const std::string& n : r.notes) os << "note: " << n << "\n";
  os << "MuJoCo warnings: " << r.mujoco_warnings.size() << "\n";
  for (const std::string& w : r.mujoco_warnings) os << "  " << w << "\n";
  return os.str();
}

// key_frames/<moment>.png and contact_sheet.png of this run; those an earlier run left are
// removed first, so a folder never shows another run's pictures.
void WriteKeyFrames(const ResultFolder& folder, const RunResult& r) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::remove_all(folder.Path("key_frames"), ec);
  fs::remove(folder.Path("contact_sheet.png"), ec);
  if (r.key_frames.frames.empty()) return;
  fs::create_directories(folder.Path("key_frames"), ec);
  if (ec)
    throw InputError(folder.Path("key_frames") + ": cannot create the key frames folder (" +
                     ec.message() + ")");
  for (const KeyFrame& k : r.key_frames.frames)
    folder.Write(std::string("key_frames/") + KeyMomentName(k.moment) + ".png", k.png);
  folder.Write("contact_sheet.png", r.key_frames.sheet_png);
}

}  // namespace

void WriteResult(const Scenario& s, RunResult& r, const std::string& out_dir) {
  const ResultFolder folder(out_dir + "/" + s.name);
  folder.Write("scenario.resolved.json", s.resolved.dump(2) + "\n");
  folder.Write("model.xml", r.model_xml);
  // Formatted through a bounded buffer: the CSV text, larger than the values, is never held.
  folder.WriteStreamed("timeseries.csv", [&r](const ByteSink& sink) { r.series.WriteCsv(sink); });
  folder.Write("run.log", RunLog(s, r));
  WriteKeyFrames(folder, r);
  folder.Write("metrics.json", r.metrics.dump(2) + "\n");  // last: marks the run complete
  r.dir = folder.dir();
}

}  // namespace fb
