// The scenario's /outputs section: what a run writes besides its metrics and series.
#pragma once

#include <string>

#include "core/config.h"

namespace fb {

struct OutputParams {
  bool key_frames = true;
  bool frames = false;
  double frames_per_s = 20.0;
  int frames_width_px = 640;
  int frames_height_px = 480;
  std::string frames_camera = "side";
  bool frames_overlay = true;
  bool frames_contact_forces = true;
  bool video = false;

  template <class V>
  void Visit(V& v) {
    v(key_frames, Flag("key_frames",
                       "render key frames (first contact, peak force, tracking start, largest "
                       "error, end) into key_frames/ and contact_sheet.png after the run; off: "
                       "forcebench run --no-key-frames; sweeps are off unless they set it"));
    v(frames, Flag("frames", "write rendered PNG frames (also: forcebench run --frames)"));
    v(frames_per_s, Number("frames_per_s", 0.01, 1000.0,
                           "frames per second of simulated time; at most one per control tick"));
    v(frames_width_px,
      Integer("frames_width_px", 16, 8192,
              "frame width; at most the model's off-screen buffer (visual/global offwidth)"));
    v(frames_height_px,
      Integer("frames_height_px", 16, 8192,
              "frame height; at most the model's off-screen buffer (visual/global offheight)"));
    v(frames_camera, Text("frames_camera",
                          "a camera of the model by name; every model has side (workpiece and "
                          "tool) and contact (close-up); free is MuJoCo's default view"));
    v(frames_overlay,
      Flag("frames_overlay", "print time, true and desired force, controller and σ"));
    v(frames_contact_forces,
      Flag("frames_contact_forces", "draw MuJoCo's contact points and force arrows"));
    v(video, Flag("video",
                  "frames, then video.mp4 assembled by ffmpeg when it is installed (also: "
                  "forcebench run --video)"));
  }
};

}  // namespace fb
