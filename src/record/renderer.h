// Off-screen rendered frames of a run (<run>/frames/): headless OSMesa rendering of
// the plant's MuJoCo model, PNG encoding on a worker thread, a contact sheet and an optional
// MP4 assembled by ffmpeg. Rendering reads the simulation state and never changes it.
//
// The rendering itself lives in a module, libforcebench_render.so (record/render_module.h),
// opened on the first call that renders, so a run without frames or key frames never maps
// OSMesa. Optional at build time (FB_HAVE_RENDER): without OSMesa and lodepng, or when the
// module cannot be opened, the FrameRecorder constructor throws an InputError that says why,
// and everything else still builds and runs.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/ticks.h"
#include "record/outputs.h"

namespace fb {

// True when this process can render: the build has rendering and its module opens (the first
// call opens it, and it stays resident from then on). Thread-safe.
bool RenderingAvailable();
// Why it cannot, in one sentence ("" when it can), e.g. "this build has no off-screen
// rendering (OSMesa)" or "the rendering module cannot be loaded: <file>: <loader's message>".
std::string RenderingUnavailableReason();

// What to render; the scenario's /outputs/frames_* rows.
struct FrameSettings {
  // Defaults: those of /outputs.
  double fps = OutputParams{}.frames_per_s;         // frames per second of simulated time [1/s]
  int width_px = OutputParams{}.frames_width_px;    // <= the model's visual/global offwidth
  int height_px = OutputParams{}.frames_height_px;  // <= the model's visual/global offheight
  // A camera of the model by name, or "free" (MuJoCo's default view).
  std::string camera = OutputParams{}.frames_camera;
  bool overlay = OutputParams{}.frames_overlay;  // time, forces, controller and σ, top left
  bool contact_forces = OutputParams{}.frames_contact_forces;  // MuJoCo's contact visualisation
  std::string controller;   // controller name shown in the overlay, e.g. "dahi (exp)"
  int encoder_threads = 1;  // PNG encoding workers off the simulation thread
};

// The /outputs/frames_* rows of a scenario (controller label and threads left to the caller).
FrameSettings FrameSettingsFrom(const OutputParams& outputs);
// The camera's id in m (-1 for "free"); throws InputError naming /outputs/frames_camera and
// listing the model's cameras when there is none of that name.
int FrameCameraId(const mjModel* m, const std::string& model_name, const std::string& camera);
// Checks the rate (at most one frame per tick), the camera and that the frame fits the model's
// off-screen buffer; throws InputError naming the /outputs/frames_* path.
void CheckFrameSettings(const mjModel* m, const std::string& model_name, const FrameSettings& s,
                        double period_s);

// The values printed on one frame, taken from the runner's row for that tick.
struct FrameText {
  double t_s = 0.0;       // t_k
  double f_true_N = 0.0;  // true normal contact force
  double f_d_N = 0.0;     // desired force
  double sigma = 0.0;     // controller σ (NaN when the controller has none)
};

// What a recorder did; timing entries are context, not results.
struct FrameStats {
  long long frames_written = 0;
  double wall_time_s = 0.0;         // from construction to Finish(), simulation included
  double render_s_per_frame = 0.0;  // mean time on the simulation thread per frame
  double encode_s_per_frame = 0.0;  // mean PNG encoding + write time (worker threads)
  double frames_per_s = 0.0;        // frames_written / wall_time_s (end to end)
  std::string dir;                  // the frames folder
};

// Frame i is due at tick round(i / (fps * T)): frame times come from the tick count, never
// from accumulated simulation time (fps <= 1/T, so no two frames share a tick).
inline Tick FrameTick(long long i, double fps, double period_s) {
  return static_cast<Tick>(std::llround(static_cast<double>(i) / (fps * period_s)));
}
// The number of frames due in ticks [0, ticks).
inline long long FramesIn(Tick ticks, double fps, double period_s) {
  if (ticks <= 0) return 0;
  long long n =
      static_cast<long long>(std::ceil((static_cast<double>(ticks) - 0.5) * fps * period_s));
  while (n > 0 && FrameTick(n - 1, fps, period_s) >= ticks) --n;
  while (FrameTick(n, fps, period_s) < ticks) ++n;
  return n;
}

class FrameRecorder {
 public:
  // Validates settings against model m (its cameras and off-screen buffer) and creates
  // frames_dir, removing frames left there by an earlier run. Throws InputError, naming the
  // scenario path (/outputs/frames_camera, /outputs/frames_width_px, ...) or the folder, for:
  // an unknown camera, a frame larger than the off-screen buffer, a rate above one frame per
  // tick, a folder that cannot be written, a build without rendering and a rendering module
  // that cannot be opened.
  // model_name names the model in messages; ticks is the run length (for the contact sheet).
  FrameRecorder(const mjModel* m, std::string model_name, const FrameSettings& settings,
                double period_s, Tick ticks, std::string frames_dir);
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  // True when a frame is due at tick k (k increasing from 0).
  bool Due(Tick k) const;
  // Renders d (read only) with text as the next frame and queues it for encoding. Blocks only
  // when the encoding queue is full. Throws InputError when a worker failed to write a frame.
  void Capture(const mjData* d, const FrameText& text);
  // Waits for the encoders, writes contact_sheet.png and returns what was done. Throws
  // InputError when a frame could not be written.
  FrameStats Finish();

  // Renders d into rgb (width*height*3 bytes, top row first) without queueing: for tests and
  // benchmarks.
  void RenderTo(const mjData* d, const FrameText& text, std::vector<unsigned char>* rgb);
  // Pixel position (column, row from the top) of world point p_W in the frame, as the camera
  // sees it at state d; false when the point is behind the camera.
  bool Project(const mjData* d, const double p_W[3], double* col, double* row) const;

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// Encodes an RGB image (top row first) as PNG with the fast settings frames use.
std::vector<unsigned char> EncodePngFast(const unsigned char* rgb, int width, int height);

// Assembles dir/frame_%06d.png into video_path (MP4, H.264) with ffmpeg found on PATH.
// Returns "" on success, otherwise one sentence saying why there is no video (ffmpeg missing
// or failed); never throws: the frames stay in place either way.
std::string AssembleVideo(const std::string& frames_dir, double fps, const std::string& video_path);

}  // namespace fb
