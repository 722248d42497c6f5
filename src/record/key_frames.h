// Key frames of a run: a few rendered frames at the moments of metrics/key_moments.h,
// named by moment, and a contact sheet that puts them beside a strip of the force trace with the
// moments marked. The moments are known only after the fact, so the runner keeps the MuJoCo
// state of each candidate tick (a StateSnapshot, a few hundred bytes) and renders them when the
// run is over: from a scratch mjData, never from the simulation's own.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <utility>
#include <vector>

#include "core/ticks.h"
#include "metrics/key_moments.h"
#include "record/renderer.h"

namespace fb {

// What mj_forward needs to reproduce a state of model m: time, positions, velocities,
// activations, controls, applied forces, mocap poses and the solver's warm start.
class StateSnapshot {
 public:
  StateSnapshot() = default;
  explicit StateSnapshot(const mjModel* m);  // allocates; Save and Restore then do not

  void Save(const mjData* d);
  // Writes the state into d (of the same model); false when nothing was saved.
  bool Restore(mjData* d) const;
  bool saved() const { return saved_; }

 private:
  std::vector<mjtNum> buf_;
  bool saved_ = false;
  int nq_ = 0, nv_ = 0, na_ = 0, nu_ = 0, nmocap_ = 0, nbody_ = 0;
};

// One moment to render: its tick, the overlay values of that tick and the saved state.
struct KeyFrameSource {
  KeyMoment moment = KeyMoment::kEnd;
  Tick tick = -1;
  FrameText text;
  const StateSnapshot* state = nullptr;
};

// The run's force trace for the contact sheet's strip (one sample per tick).
struct ForceTrace {
  std::vector<double> t_s, f_true_N, f_d_N;
};

struct KeyFrame {
  KeyMoment moment = KeyMoment::kEnd;
  Tick tick = -1;
  FrameText text;
  std::string png;  // key_frames/<moment>.png
};

// The contact sheet's caption: a title above the force strip and rows of (label, value) in the
// sheet's free cell, e.g. ("overshoot", "12.3 %").
struct SheetCaption {
  std::string title;
  std::vector<std::pair<std::string, std::string>> rows;
};

struct KeyFrames {
  std::vector<KeyFrame> frames;
  std::string sheet_png;     // contact_sheet.png
  double wall_time_s = 0.0;  // rendering and encoding, all of it
};

// Renders each source with an overlay naming the moment, time, forces, controller and σ, and
// the contact sheet. s gives the camera, size, overlay and contact-force
// settings. Throws InputError for settings the model cannot render (camera, size) and in a
// build without rendering, MujocoError when MuJoCo fails.
KeyFrames RenderKeyFrames(const mjModel* m, const std::string& model_name, const FrameSettings& s,
                          const std::vector<KeyFrameSource>& sources, const ForceTrace& trace,
                          const SheetCaption& caption);

}  // namespace fb
