// The rendering module's FrameRecorder (OSMesa): validation, the frame schedule, the overlay
// text, the contact sheet. Rendering happens on the calling (simulation) thread, encoding in the
// EncodePool.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/errors.h"
#include "record/render/render_internal.h"
#include "record/render_module.h"
#include "record/renderer.h"
#include "record/result_folder.h"

namespace fb::render {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kSheetTiles = 6;   // frames on the contact sheet
constexpr int kSheetCols = 3;    // ... in this many columns
constexpr int kTileMaxPx = 320;  // tile width at most (frames are downscaled by a whole factor)
constexpr int kQueueFrames = 4;  // frames rendered ahead of the encoders at most

// Creates dir, checks it can be written and removes frames an earlier run left there (so a
// shorter run never shows, or assembles into a video, a longer run's tail).
void PrepareFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(dir + ": cannot create the frames folder" +
                     (ec ? " (" + ec.message() + ")" : std::string(" (a file is in the way)")));
  const std::string probe = dir + "/.forcebench-write-probe";
  {
    std::ofstream out(probe);
    if (!out) throw InputError(dir + ": the frames folder is not writable");
  }
  fs::remove(probe, ec);
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const bool ours = (name.rfind("frame_", 0) == 0 || name.rfind("contact_sheet", 0) == 0) &&
                      (name.find(".png") != std::string::npos);
    if (ours) fs::remove(e.path(), ec);
  }
}

class OsmesaRecorder final : public Recorder {
 public:
  OsmesaRecorder(const mjModel* m, std::string model_name, const FrameSettings& s, double period_s,
                 Tick ticks, std::string dir)
      : s_(s), period_s_(period_s), dir_(std::move(dir)), t0_(Clock::now()) {
    CheckFrameSettings(m, model_name, s, period_s);
    const int cam = FrameCameraId(m, model_name, s.camera);
    PrepareFolder(dir_);
    gl_ = std::make_unique<GlScene>(m, cam, s.width_px, s.height_px, s.contact_forces);
    pool_ = std::make_unique<EncodePool>(s.width_px, s.height_px, kQueueFrames,
                                         std::max(1, s.encoder_threads), dir_);
    rgb_scratch_.assign(static_cast<std::size_t>(3) * s.width_px * s.height_px, 0);
    PlanSheet(FramesIn(ticks, s.fps, period_s));
  }

  bool Due(Tick k) const override { return k == FrameTick(next_, s_.fps, period_s_); }

  void Capture(const mjData* d, const FrameText& text) override {
    const std::string err = pool_->Error();
    if (!err.empty()) throw InputError(err);
    const int slot = pool_->Acquire();
    const auto t0 = Clock::now();
    Render(d, text, pool_->Buffer(slot));
    render_s_ += std::chrono::duration<double>(Clock::now() - t0).count();
    int factor = 0, x = 0, y = 0;
    const auto it = std::find(sheet_frames_.begin(), sheet_frames_.end(), next_);
    if (it != sheet_frames_.end()) {
      const int tile = static_cast<int>(it - sheet_frames_.begin());
      factor = factor_;
      x = (tile % kSheetCols) * (tile_w_ + kGap) + kGap;
      y = (tile / kSheetCols) * (tile_h_ + kGap) + kGap;
    }
    pool_->Submit(slot, next_, factor, x, y);
    ++next_;
  }

  FrameStats Finish() override {
    pool_->Drain();
    const std::string err = pool_->Error();
    if (!err.empty()) throw InputError(err);
    if (pool_->Written() > 0) {
      const std::vector<unsigned char> png =
          EncodePng(pool_->sheet().data(), pool_->sheet_width(), pool_->sheet_height());
      WriteFileAtomic(dir_ + "/contact_sheet.png", std::string(png.begin(), png.end()));
    }
    FrameStats st;
    st.frames_written = pool_->Written();
    st.wall_time_s = std::chrono::duration<double>(Clock::now() - t0_).count();
    if (st.frames_written > 0) {
      st.render_s_per_frame = render_s_ / static_cast<double>(st.frames_written);
      st.encode_s_per_frame = pool_->EncodeSeconds() / static_cast<double>(st.frames_written);
    }
    st.frames_per_s = st.wall_time_s > 0 ? st.frames_written / st.wall_time_s : 0.0;
    st.dir = dir_;
    return st;
  }

  void RenderTo(const mjData* d, const FrameText& text, std::vector<unsigned char>* rgb) override {
    Render(d, text, rgb_scratch_.data());
    const std::size_t row = static_cast<std::size_t>(3) * s_.width_px;
    rgb->resize(row * s_.height_px);
    for (int y = 0; y < s_.height_px; ++y)
      std::copy_n(rgb_scratch_.data() + row * (s_.height_px - 1 - y), row, rgb->data() + row * y);
  }

  bool Project(const mjData* d, const double p[3], double* col, double* row) const override {
    return gl_->Project(d, p, col, row);
  }

 private:
  static constexpr int kGap = 4;  // px between contact-sheet tiles

  void PlanSheet(long long frames) {
    const int tiles = static_cast<int>(std::min<long long>(kSheetTiles, frames));
    if (tiles == 0) return;
    factor_ = std::max(1, (s_.width_px + kTileMaxPx - 1) / kTileMaxPx);
    tile_w_ = s_.width_px / factor_;
    tile_h_ = s_.height_px / factor_;
    const int cols = std::min(kSheetCols, tiles);
    const int rows = (tiles + kSheetCols - 1) / kSheetCols;
    pool_->SetSheet(cols * (tile_w_ + kGap) + kGap, rows * (tile_h_ + kGap) + kGap);
    // Evenly spread over the run, first and last frame included.
    for (int j = 0; j < tiles; ++j)
      sheet_frames_.push_back(tiles == 1 ? 0 : std::llround(j * (frames - 1.0) / (tiles - 1)));
  }

  // Renders into a bottom-up buffer; the overlay text is formatted into fixed buffers.
  void Render(const mjData* d, const FrameText& t, unsigned char* rgb) {
    if (!s_.overlay) {
      gl_->Render(d, nullptr, nullptr, rgb);
      return;
    }
    char sigma[32];
    if (std::isfinite(t.sigma))
      std::snprintf(sigma, sizeof(sigma), "%.5f", t.sigma);
    else
      std::snprintf(sigma, sizeof(sigma), "-");
    std::snprintf(values_, sizeof(values_), "%.3f s\n%.2f N\n%.2f N\n%s\n%s", t.t_s, t.f_true_N,
                  t.f_d_N, s_.controller.c_str(), sigma);
    gl_->Render(d, "time\nforce (true)\nforce (desired)\ncontroller\nsigma", values_, rgb);
  }

  FrameSettings s_;
  double period_s_;
  std::string dir_;
  Clock::time_point t0_;
  std::unique_ptr<GlScene> gl_;
  std::unique_ptr<EncodePool> pool_;
  std::vector<unsigned char> rgb_scratch_;
  long long next_ = 0;  // index of the next frame
  double render_s_ = 0.0;
  std::vector<long long> sheet_frames_;
  int factor_ = 1, tile_w_ = 0, tile_h_ = 0;
  char values_[256] = "";
};

}  // namespace

std::unique_ptr<Recorder> MakeOsmesaRecorder(const mjModel* m, std::string model_name,
                                             const FrameSettings& settings, double period_s,
                                             Tick ticks, std::string frames_dir) {
  return std::make_unique<OsmesaRecorder>(m, std::move(model_name), settings, period_s, ticks,
                                          std::move(frames_dir));
}

}  // namespace fb::render
