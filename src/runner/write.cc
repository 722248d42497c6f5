#include <sstream>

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
  for (const std::string& n : r.notes) os << "note: " << n << "\n";
  os << "MuJoCo warnings: " << r.mujoco_warnings.size() << "\n";
  for (const std::string& w : r.mujoco_warnings) os << "  " << w << "\n";
  return os.str();
}

}  // namespace

void WriteResult(const Scenario& s, RunResult& r, const std::string& out_dir) {
  const ResultFolder folder(out_dir + "/" + s.name);
  folder.Write("scenario.resolved.json", s.resolved.dump(2) + "\n");
  folder.Write("model.xml", r.model_xml);
  folder.Write("timeseries.csv", r.series.ToCsv());
  folder.Write("run.log", RunLog(s, r));
  folder.Write("metrics.json", r.metrics.dump(2) + "\n");  // last: marks the run complete
  r.dir = folder.dir();
}

}  // namespace fb
