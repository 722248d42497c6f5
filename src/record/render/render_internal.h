// Pieces of the rendering module (libforcebench_render.so, built only when FB_HAVE_RENDER): the
// GL scene that renders on the simulation thread, the pool of PNG encoders that runs beside it,
// and the functions record/render_module.h's Module hands out.
#pragma once

#include <mujoco/mujoco.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "record/key_frames.h"
#include "record/render_module.h"
#include "record/renderer.h"

namespace fb::render {

// The module's FrameRecorder (frame_recorder.cc), key frames (key_frames.cc) and video
// (video.cc): what FrameRecorder, RenderKeyFrames and AssembleVideo of record/ document.
std::unique_ptr<Recorder> MakeOsmesaRecorder(const mjModel* m, std::string model_name,
                                             const FrameSettings& settings, double period_s,
                                             Tick ticks, std::string frames_dir);
KeyFrames RenderKeyFramesGl(const mjModel* m, const std::string& model_name, const FrameSettings& s,
                            const std::vector<KeyFrameSource>& sources, const ForceTrace& trace,
                            const SheetCaption& caption);
std::string AssembleVideoFfmpeg(const std::string& frames_dir, double fps,
                                const std::string& video_path);

// An OSMesa context with MuJoCo's scene and render context for one model, camera and size.
// Lives on one thread (the one that made it); every call makes its context current first.
class GlScene {
 public:
  // camera_id: a model camera, or -1 for MuJoCo's free camera. Throws InputError when OSMesa
  // or MuJoCo cannot make the context (names what failed).
  GlScene(const mjModel* m, int camera_id, int width_px, int height_px, bool contact_forces);
  ~GlScene();
  GlScene(const GlScene&) = delete;
  GlScene& operator=(const GlScene&) = delete;

  // Renders state d (read only) and, when labels is not null, the two-column overlay; reads
  // the frame back into rgb (width*height*3 bytes, bottom row first, as OpenGL stores it).
  void Render(const mjData* d, const char* labels, const char* values, unsigned char* rgb);
  // Renders a 2D panel of width x height px (at most the off-screen buffer): background colour
  // rgb_bg, the figure when fig is not null, and the overlay text (labels/values, may be null)
  // at the top left; reads it back into rgb (bottom row first).
  void RenderPanel(int width_px, int height_px, const float rgb_bg[3], mjvFigure* fig,
                   const char* labels, const char* values, unsigned char* rgb);
  int max_width() const { return con_.offWidth; }
  // Column and row (from the top) of world point p in the frame; false when behind the camera.
  bool Project(const mjData* d, const double p[3], double* col, double* row);

 private:
  void MakeCurrent();
  void UpdateScene(const mjData* d);

  const mjModel* m_;
  int width_, height_;
  void* osmesa_ = nullptr;                 // OSMesaContext, kept opaque here
  bool cached_ = false;                    // the thread's kept context (not destroyed here)
  std::vector<unsigned char> window_buf_;  // OSMesa's (unused) default framebuffer
  mjvScene scn_;
  mjrContext con_;
  mjvCamera cam_;
  mjvOption opt_;
  mjvPerturb pert_;
};

// Fast PNG encoding of an RGB image given top row first (lodepng, settings chosen by measure).
std::vector<unsigned char> EncodePng(const unsigned char* rgb, int width, int height);

// Box-filter downscale of a bottom-up RGB frame by an integer factor into a top-down tile of
// the contact sheet at (x0, y0).
void DownscaleInto(const unsigned char* frame_bottom_up, int width, int height, int factor,
                   unsigned char* sheet, int sheet_width, int x0, int y0);

// A fixed pool of frame buffers and encoder threads. The simulation thread acquires a free
// buffer, renders into it and submits it; a worker flips, encodes and writes it atomically as
// dir/frame_NNNNNN.png, then frees the buffer. With every buffer in use, Acquire() waits: a
// bounded queue, so memory stays fixed however slow the disk is.
class EncodePool {
 public:
  // Allocates buffers of width*height*3 bytes and starts threads workers.
  EncodePool(int width, int height, int buffers, int threads, std::string dir);
  ~EncodePool();  // drains and joins
  EncodePool(const EncodePool&) = delete;
  EncodePool& operator=(const EncodePool&) = delete;

  // A free buffer (bottom-up RGB) to render into; waits while all are in use.
  int Acquire();
  unsigned char* Buffer(int slot) { return buffers_[slot].data(); }
  // Queues the buffer as frame number index. thumb_* place its thumbnail on the contact sheet
  // (thumb_factor 0: not on the sheet).
  void Submit(int slot, long long index, int thumb_factor, int thumb_x, int thumb_y);
  // Waits until every submitted frame is written; joins the workers. Idempotent.
  void Drain();

  // The first write error ("" when none); frames written; total encode+write time [s].
  std::string Error();
  long long Written();
  double EncodeSeconds();

  // The contact sheet the workers draw thumbnails into (top row first, RGB).
  void SetSheet(int width, int height);
  const std::vector<unsigned char>& sheet() const { return sheet_; }
  int sheet_width() const { return sheet_w_; }
  int sheet_height() const { return sheet_h_; }

 private:
  struct Job {
    int slot;
    long long index;
    int thumb_factor, thumb_x, thumb_y;
  };
  void Work();

  int width_, height_;
  std::string dir_;
  std::vector<std::vector<unsigned char>> buffers_;
  std::vector<int> free_;  // free slots (capacity = buffers)
  std::vector<Job> ring_;  // queued jobs (capacity = buffers)
  std::size_t head_ = 0, count_ = 0;
  bool stop_ = false;
  std::mutex mu_;
  std::condition_variable job_ready_, slot_free_;
  std::vector<std::thread> threads_;
  std::string error_;
  long long written_ = 0;
  double encode_s_ = 0.0;
  std::vector<unsigned char> sheet_;
  int sheet_w_ = 0, sheet_h_ = 0;
};

}  // namespace fb::render
