// Key frames inside a run (internal to the runner): the states kept while the run
// goes, and their rendering once its metrics are known.
#pragma once

#include <array>
#include <string>

#include "metrics/key_moments.h"
#include "plant/plant.h"
#include "record/key_frames.h"
#include "runner/run.h"

namespace fb {

// The state of each key moment's current tick (a few hundred bytes each, allocated here, so
// Observe allocates nothing).
class KeyMomentStates {
 public:
  KeyMomentStates(const mjModel* m, const MetricsConfig& cfg);
  // Tick k's sample; d is the simulation's state at t_k (read only).
  void Observe(Tick k, const mjData* d, const FrameText& text);

  const KeyMomentTracker& tracker() const { return tracker_; }
  const StateSnapshot& state(std::size_t i) const { return states_[i]; }
  const FrameText& text(std::size_t i) const { return texts_[i]; }

 private:
  KeyMomentTracker tracker_;
  std::array<StateSnapshot, kKeyMoments> states_;
  std::array<FrameText, kKeyMoments> texts_;
};

// Renders the key frames of a finished run (after ComputeRunMetrics) into r: key_frames and
// key_frames_status ("written", "unavailable" in a build without rendering, "failed" with the
// reason, the run's results standing). Never throws for a rendering failure.
void RenderRunKeyFrames(const Scenario& s, const std::string& controller_label, const Plant& plant,
                        const KeyMomentStates& km, RunResult* r);

}  // namespace fb
