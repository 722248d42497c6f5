// Frame settings from the scenario and their checks against a model: compiled with or without
// rendering, so that scenarios are validated before anything runs.
#include <string>

#include "core/errors.h"
#include "record/renderer.h"

namespace fb {
namespace {

std::string Px(int w, int h) { return std::to_string(w) + " x " + std::to_string(h) + " px"; }

}  // namespace

FrameSettings FrameSettingsFrom(const OutputParams& o) {
  FrameSettings fs;
  fs.fps = o.frames_per_s;
  fs.width_px = o.frames_width_px;
  fs.height_px = o.frames_height_px;
  fs.camera = o.frames_camera;
  fs.overlay = o.frames_overlay;
  fs.contact_forces = o.frames_contact_forces;
  return fs;
}

// Validation that needs no GL: throws InputError naming the scenario path.
int FrameCameraId(const mjModel* m, const std::string& model_name, const std::string& camera) {
  const int id = mj_name2id(m, mjOBJ_CAMERA, camera.c_str());
  if (id >= 0 || camera == "free") return id;
  std::string names;
  for (int i = 0; i < m->ncam; ++i) {
    const char* n = mj_id2name(m, mjOBJ_CAMERA, i);
    names += std::string(names.empty() ? "" : ", ") + (n ? n : "(unnamed)");
  }
  throw InputError("/outputs/frames_camera: the model " + model_name + " has no camera named \"" +
                   camera + "\"; its cameras: " + (names.empty() ? "none" : names) +
                   " (or \"free\" for MuJoCo's default view)");
}

void CheckFrameSettings(const mjModel* m, const std::string& model_name, const FrameSettings& s,
                        double period_s) {
  if (!(s.fps > 0.0) || s.fps * period_s > 1.0 + 1e-9)
    throw InputError("/outputs/frames_per_s: " + std::to_string(s.fps) +
                     " is more than one frame per control tick; allowed (0, " +
                     std::to_string(1.0 / period_s) + "]");
  FrameCameraId(m, model_name, s.camera);
  const int ow = m->vis.global.offwidth, oh = m->vis.global.offheight;
  const std::string why = " is larger than the off-screen buffer of " + model_name + ", " +
                          Px(ow, oh) +
                          " (raise <visual><global offwidth/offheight> in the model or ask for a "
                          "smaller frame)";
  if (s.width_px > ow)
    throw InputError("/outputs/frames_width_px: " + std::to_string(s.width_px) + " px" + why);
  if (s.height_px > oh)
    throw InputError("/outputs/frames_height_px: " + std::to_string(s.height_px) + " px" + why);
}

}  // namespace fb
