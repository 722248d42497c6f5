#include "runner/key_frames.h"

#include <cmath>
#include <cstdio>
#include <exception>

#include "plant/mujoco/mujoco_guard.h"
#include "record/outputs.h"
#include "record/renderer.h"

namespace fb {
namespace {

std::string Percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f %%", x);
  return std::isfinite(x) ? buf : "-";
}

std::string Newtons(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f N", x);
  return std::isfinite(x) ? buf : "-";
}

}  // namespace

KeyMomentStates::KeyMomentStates(const mjModel* m, const MetricsConfig& cfg) : tracker_(cfg) {
  for (StateSnapshot& st : states_) st = StateSnapshot(m);
}

void KeyMomentStates::Observe(Tick k, const mjData* d, const FrameText& text) {
  const unsigned now = tracker_.Observe(k, text.t_s, text.f_true_N, text.f_d_N);
  for (std::size_t i = 0; i < kKeyMoments; ++i)
    if (now & (1u << i)) {
      states_[i].Save(d);
      texts_[i] = text;
    }
}

// Renders the key frames of a finished run into r (status, frames, contact sheet). A failure
// to render leaves the run's results as they are and says why.
void RenderRunKeyFrames(const Scenario& s, const std::string& controller_label, const Plant& plant,
                        const KeyMomentStates& km, RunResult* r) {
  if (!RenderingAvailable()) {
    r->key_frames_status = "unavailable";
    r->key_frames_reason = RenderingUnavailableReason();
    return;
  }
  std::vector<KeyFrameSource> sources;
  for (std::size_t i = 0; i < kKeyMoments; ++i) {
    const auto m = static_cast<KeyMoment>(i);
    if (km.tracker().TickOf(m) >= 0)
      sources.push_back(KeyFrameSource{m, km.tracker().TickOf(m), km.text(i), &km.state(i)});
  }
  FrameSettings fs = FrameSettingsFrom(s.outputs.As<OutputParams>());
  fs.controller = controller_label;
  const ForceTrace trace{r->series.Column("t_s"), r->series.Column("f_true_N"),
                         r->series.Column("f_d_N")};
  SheetCaption cap;
  cap.title = s.name;  // the controller is in the caption's rows
  cap.rows = {{"controller", controller_label},
              {"outcome", OutcomeName(r->outcome)},
              {"overshoot", Percent(r->force_true.contact.overshoot_pct)},
              {"peak force", Newtons(r->force_true.contact.peak_force_N)},
              {"tracking RMSE", Newtons(r->force_true.tracking.rmse_N)},
              {"stability", VerdictName(r->stability.verdict)}};
  try {
    r->key_frames = RenderKeyFrames(plant.model(), plant.ModelName(), fs, sources, trace, cap);
    r->key_frames_status = "written";
  } catch (const std::exception& e) {
    r->key_frames = KeyFrames{};
    r->key_frames_status = "failed";
    r->key_frames_reason = e.what();
    r->notes.push_back(std::string("no key frames: ") + e.what());
  }
  // Warnings of the scratch state's evaluation belong to the rendering, not to the run.
  for (const std::string& w : TakeMujocoWarnings())
    r->notes.push_back("MuJoCo warned while rendering key frames: " + w);
}

}  // namespace fb
