// Key frames and their contact sheet, rendered with OSMesa after the run from saved states.
//
// Sheet layout (frames of w x h px, tiles downscaled by a whole factor to at most 320 px wide):
//   [tile 1][tile 2][tile 3]      each tile above a band in its moment's colour:
//   [tile 4][tile 5][caption]     "peak force | 0.512 s  35.12 N"
//   [force trace strip, the moments marked in their colours                ]
#include "record/key_frames.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>

#include "core/errors.h"
#include "plant/mujoco/mujoco_guard.h"
#include "record/render/render_internal.h"

namespace fb {
namespace {

constexpr int kCols = 3;  // tiles per row
constexpr int kTileMaxPx = 320;
constexpr int kGap = 4;        // px between cells
constexpr int kBandPx = 28;    // the label band under a tile
constexpr int kStripPx = 240;  // the force strip's height
constexpr int kBuckets = 450;  // min/max pairs per force line (mjMAXLINEPNT = 1000 points)

// One colour per moment, in KeyMoment order; the strip's markers use the same.
constexpr float kMomentRgb[kKeyMoments][3] = {
    {0.30f, 0.65f, 1.00f},  // first contact: blue
    {0.95f, 0.30f, 0.25f},  // peak force: red
    {0.35f, 0.80f, 0.35f},  // tracking start: green
    {0.95f, 0.65f, 0.15f},  // largest error: orange
    {0.70f, 0.55f, 1.00f},  // end: violet
};
constexpr float kSheetRgb[3] = {0.10f, 0.10f, 0.12f};

using Clock = std::chrono::steady_clock;
using Image = std::vector<unsigned char>;  // RGB

void FlipInto(const unsigned char* bottom_up, int w, int h, Image* top_down) {
  const std::size_t row = static_cast<std::size_t>(3) * w;
  top_down->resize(row * h);
  for (int y = 0; y < h; ++y)
    std::copy_n(bottom_up + row * (h - 1 - y), row, top_down->data() + row * y);
}

// Copies a bottom-up w x h image into the top-down sheet at (x0, y0).
void BlitInto(const unsigned char* bottom_up, int w, int h, Image* sheet, int sheet_w, int x0,
              int y0) {
  const std::size_t row = static_cast<std::size_t>(3) * w;
  for (int y = 0; y < h; ++y)
    std::copy_n(bottom_up + row * (h - 1 - y), row,
                sheet->data() + 3 * (static_cast<std::size_t>(y0 + y) * sheet_w + x0));
}

std::string Png(const Image& rgb, int w, int h) {
  const std::vector<unsigned char> png = render::EncodePng(rgb.data(), w, h);
  return std::string(png.begin(), png.end());
}

// Fills line i of fig with (t, x) decimated to min/max pairs per bucket, so a peak of a long
// run is never dropped from the strip.
void TraceLine(mjvFigure* fig, int i, const std::vector<double>& t, const std::vector<double>& x) {
  const std::size_t n = std::min(t.size(), x.size());
  const std::size_t per = std::max<std::size_t>(1, (n + kBuckets - 1) / kBuckets);
  int p = 0;
  for (std::size_t b = 0; b < n && p + 2 <= mjMAXLINEPNT; b += per) {
    const std::size_t e = std::min(n, b + per);
    std::size_t lo = b, hi = b;
    for (std::size_t k = b; k < e; ++k) {
      if (x[k] < x[lo]) lo = k;
      if (x[k] > x[hi]) hi = k;
    }
    for (std::size_t k : {std::min(lo, hi), std::max(lo, hi)}) {
      fig->linedata[i][2 * p] = static_cast<float>(t[k]);
      fig->linedata[i][2 * p + 1] = static_cast<float>(x[k]);
      ++p;
    }
  }
  fig->linepnt[i] = p;
}

std::unique_ptr<mjvFigure> StripFigure(const ForceTrace& tr, const std::vector<KeyFrame>& frames,
                                       const std::string& title) {
  auto fig = std::make_unique<mjvFigure>();
  mjv_defaultFigure(fig.get());
  // No legend: it would hide the end of the trace; the title says which line is which and
  // the tiles' bands name the markers in their colours.
  fig->flg_legend = 0;
  fig->flg_extend = 0;
  fig->gridsize[0] = 11;
  for (int c = 0; c < 3; ++c) fig->figurergba[c] = kSheetRgb[c];
  fig->figurergba[3] = 1.0f;
  std::snprintf(fig->title, sizeof(fig->title), "%s  -  white: true force, grey: desired",
                title.c_str());
  std::snprintf(fig->xlabel, sizeof(fig->xlabel), "time (s)");
  std::snprintf(fig->xformat, sizeof(fig->xformat), "%%.1f");
  // A y axis of round numbers: 4 intervals of 1, 2, 2.5 or 5 x 10^k newtons from 0 (or
  // below, when the force went negative) to above the largest force.
  double lo = 0.0, hi = 0.0;
  for (double f : tr.f_true_N)
    if (std::isfinite(f)) lo = std::min(lo, f), hi = std::max(hi, f);
  for (double f : tr.f_d_N)
    if (std::isfinite(f)) hi = std::max(hi, f);
  const double raw = std::max((hi - lo) * 1.05, 1e-3) / 4.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * decade;
  for (double mult : {1.0, 2.0, 2.5, 5.0})
    if (mult * decade >= raw) {
      step = mult * decade;
      break;
    }
  lo = -step * std::ceil(-lo / step - 1e-9);
  const int intervals = std::max(1, static_cast<int>(std::ceil((hi * 1.05 - lo) / step - 1e-9)));
  hi = lo + intervals * step;
  fig->gridsize[1] = intervals + 1;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9))) +
                       (std::fabs(step / decade - 2.5) < 1e-9 && step < 10.0 ? 1 : 0);
  std::snprintf(fig->yformat, sizeof(fig->yformat), "%%.%df N", decimals);
  // The run's end: the last sample's time plus one tick.
  const double t_end = tr.t_s.size() < 2 ? 1.0 : 2.0 * tr.t_s.back() - tr.t_s[tr.t_s.size() - 2];
  fig->range[0][0] = 0.0f;
  fig->range[0][1] = static_cast<float>(t_end);
  fig->range[1][0] = static_cast<float>(lo);
  fig->range[1][1] = static_cast<float>(hi);

  TraceLine(fig.get(), 0, tr.t_s, tr.f_true_N);
  std::snprintf(fig->linename[0], sizeof(fig->linename[0]), "force (true)");
  fig->linergb[0][0] = fig->linergb[0][1] = fig->linergb[0][2] = 0.95f;
  TraceLine(fig.get(), 1, tr.t_s, tr.f_d_N);
  std::snprintf(fig->linename[1], sizeof(fig->linename[1]), "force (desired)");
  fig->linergb[1][0] = fig->linergb[1][1] = fig->linergb[1][2] = 0.55f;
  int line = 2;
  for (const KeyFrame& k : frames) {
    const auto m = static_cast<std::size_t>(k.moment);
    const float t = static_cast<float>(k.text.t_s);
    const float y[2] = {static_cast<float>(lo), static_cast<float>(hi)};
    for (int j = 0; j < 2; ++j) {
      fig->linedata[line][2 * j] = t;
      fig->linedata[line][2 * j + 1] = y[j];
    }
    fig->linepnt[line] = 2;
    for (int c = 0; c < 3; ++c) fig->linergb[line][c] = kMomentRgb[m][c];
    std::snprintf(fig->linename[line], sizeof(fig->linename[line]), "%s", KeyMomentLabel(k.moment));
    ++line;
  }
  return fig;
}

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

}  // namespace

KeyFrames render::RenderKeyFramesGl(const mjModel* m, const std::string& model_name,
                                    const FrameSettings& s,
                                    const std::vector<KeyFrameSource>& sources,
                                    const ForceTrace& trace, const SheetCaption& caption) {
  const auto t0 = Clock::now();
  const int cam = FrameCameraId(m, model_name, s.camera);
  const int w = s.width_px, h = s.height_px;
  render::GlScene gl(m, cam, w, h, s.contact_forces);
  mjData* made = nullptr;
  CallMujoco("making the key frames' data", [m, &made] { made = mj_makeData(m); });
  const std::unique_ptr<mjData, DataDeleter> d(made);

  KeyFrames out;
  Image bottom_up(static_cast<std::size_t>(3) * w * h);
  std::vector<std::future<std::string>> encoded;
  const int factor = std::max(1, (w + kTileMaxPx - 1) / kTileMaxPx);
  const int tile_w = w / factor, tile_h = h / factor;
  const int cells = static_cast<int>(sources.size()) + 1;  // + the caption
  const int rows = (cells + kCols - 1) / kCols;
  const int cell_h = tile_h + kBandPx;
  const int sheet_w = kCols * (tile_w + kGap) + kGap;
  const int strip_w = std::min(sheet_w - 2 * kGap, gl.max_width());
  const int strip_y = rows * (cell_h + kGap) + kGap;
  const int sheet_h = strip_y + kStripPx + kGap;
  Image sheet(static_cast<std::size_t>(3) * sheet_w * sheet_h);
  for (std::size_t i = 0; i < sheet.size(); ++i)
    sheet[i] = static_cast<unsigned char>(255.0f * kSheetRgb[i % 3]);
  Image band(static_cast<std::size_t>(3) * tile_w * kBandPx);
  char labels[128], values[256];

  for (std::size_t i = 0; i < sources.size(); ++i) {
    const KeyFrameSource& src = sources[i];
    if (!src.state || !src.state->Restore(d.get())) continue;
    CallMujoco("evaluating a key frame's state", [m, dd = d.get()] { mj_forward(m, dd); });
    const FrameText& t = src.text;
    char sigma[32] = "-";
    if (std::isfinite(t.sigma)) std::snprintf(sigma, sizeof(sigma), "%.5f", t.sigma);
    std::snprintf(labels, sizeof(labels),
                  "moment\ntime\nforce (true)\nforce (desired)\ncontroller\nsigma");
    std::snprintf(values, sizeof(values), "%s\n%.3f s\n%.2f N\n%.2f N\n%s\n%s",
                  KeyMomentLabel(src.moment), t.t_s, t.f_true_N, t.f_d_N, s.controller.c_str(),
                  sigma);
    gl.Render(d.get(), s.overlay ? labels : nullptr, s.overlay ? values : nullptr,
              bottom_up.data());
    // Encoded beside the rendering of the next frame (PNG encoding is the larger part).
    auto top_down = std::make_shared<Image>();
    FlipInto(bottom_up.data(), w, h, top_down.get());
    out.frames.push_back(KeyFrame{src.moment, src.tick, t, ""});
    encoded.push_back(
        std::async(std::launch::async, [top_down, w, h] { return Png(*top_down, w, h); }));

    // The tile and its band (moment, time, force at full size, so it stays legible).
    const int cell = static_cast<int>(out.frames.size()) - 1;  // this frame's place
    const int col = cell % kCols, row = cell / kCols;
    const int x0 = kGap + col * (tile_w + kGap), y0 = kGap + row * (cell_h + kGap);
    render::DownscaleInto(bottom_up.data(), w, h, factor, sheet.data(), sheet_w, x0, y0);
    std::snprintf(labels, sizeof(labels), "%s", KeyMomentLabel(src.moment));
    std::snprintf(values, sizeof(values), "%.3f s   %.2f N", t.t_s, t.f_true_N);
    gl.RenderPanel(tile_w, kBandPx, kMomentRgb[static_cast<std::size_t>(src.moment)], nullptr,
                   labels, values, band.data());
    BlitInto(band.data(), tile_w, kBandPx, &sheet, sheet_w, x0, y0 + tile_h);
  }

  // The caption in the cell after the last tile.
  {
    const int i = static_cast<int>(out.frames.size());
    const int x0 = kGap + (i % kCols) * (tile_w + kGap), y0 = kGap + (i / kCols) * (cell_h + kGap);
    std::string l, v;
    for (const auto& [label, value] : caption.rows) {
      l += (l.empty() ? "" : "\n") + label;
      v += (v.empty() ? "" : "\n") + value;
    }
    Image card(static_cast<std::size_t>(3) * tile_w * cell_h);
    const float bg[3] = {0.16f, 0.16f, 0.19f};
    gl.RenderPanel(tile_w, cell_h, bg, nullptr, l.c_str(), v.c_str(), card.data());
    BlitInto(card.data(), tile_w, cell_h, &sheet, sheet_w, x0, y0);
  }

  // The force strip with the moments marked.
  {
    const std::unique_ptr<mjvFigure> fig = StripFigure(trace, out.frames, caption.title);
    Image strip(static_cast<std::size_t>(3) * strip_w * kStripPx);
    gl.RenderPanel(strip_w, kStripPx, kSheetRgb, fig.get(), nullptr, nullptr, strip.data());
    BlitInto(strip.data(), strip_w, kStripPx, &sheet, sheet_w, (sheet_w - strip_w) / 2, strip_y);
  }
  out.sheet_png = Png(sheet, sheet_w, sheet_h);
  for (std::size_t i = 0; i < encoded.size(); ++i) out.frames[i].png = encoded[i].get();
  out.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace fb
