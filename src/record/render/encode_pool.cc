// PNG encoding beside the simulation: lodepng with fast settings, on worker threads that write
// each frame atomically (tmp + rename) into the frames folder.
#include <lodepng.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/errors.h"
#include "record/render/render_internal.h"
#include "record/result_folder.h"

namespace fb::render {

std::vector<unsigned char> EncodePng(const unsigned char* rgb, int width, int height) {
  LodePNGState st;
  lodepng_state_init(&st);
  // lodepng's defaults spend almost all their time in the "minsum" filter search and lazy
  // matching. No filter, no lazy matching and a fixed RGB format (no colour analysis) encode a
  // frame a few times faster; a smaller window or Huffman-only saves little time for much
  // bigger files (bench/render_bench BM_EncodePng compares the settings).
  st.encoder.auto_convert = 0;
  st.encoder.filter_strategy = LFS_ZERO;
  st.encoder.zlibsettings.btype = 2;
  st.encoder.zlibsettings.use_lz77 = 1;
  st.encoder.zlibsettings.windowsize = 2048;
  st.encoder.zlibsettings.lazymatching = 0;
  st.info_raw.colortype = LCT_RGB;
  st.info_raw.bitdepth = 8;
  st.info_png.color.colortype = LCT_RGB;
  st.info_png.color.bitdepth = 8;
  unsigned char* out = nullptr;
  std::size_t size = 0;
  const unsigned err = lodepng_encode(&out, &size, rgb, static_cast<unsigned>(width),
                                      static_cast<unsigned>(height), &st);
  lodepng_state_cleanup(&st);
  std::vector<unsigned char> png;
  if (!err) png.assign(out, out + size);
  std::free(out);
  if (err) throw InputError(std::string("PNG encoding failed: ") + lodepng_error_text(err));
  return png;
}

void DownscaleInto(const unsigned char* frame, int width, int height, int factor,
                   unsigned char* sheet, int sheet_width, int x0, int y0) {
  const int tw = width / factor, th = height / factor;
  const int n = factor * factor;
  for (int ty = 0; ty < th; ++ty) {
    for (int tx = 0; tx < tw; ++tx) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        // The frame is bottom-up: top row ty*factor + dy is stored at height - 1 - that.
        const unsigned char* row = frame + 3 * (height - 1 - (ty * factor + dy)) * width;
        for (int dx = 0; dx < factor; ++dx)
          for (int c = 0; c < 3; ++c) sum[c] += row[3 * (tx * factor + dx) + c];
      }
      unsigned char* px = sheet + 3 * ((y0 + ty) * sheet_width + x0 + tx);
      for (int c = 0; c < 3; ++c) px[c] = static_cast<unsigned char>(sum[c] / n);
    }
  }
}

EncodePool::EncodePool(int width, int height, int buffers, int threads, std::string dir)
    : width_(width), height_(height), dir_(std::move(dir)) {
  buffers_.resize(static_cast<std::size_t>(buffers));
  for (int i = 0; i < buffers; ++i) {
    buffers_[i].assign(static_cast<std::size_t>(3) * width * height, 0);
    free_.push_back(i);
  }
  ring_.resize(static_cast<std::size_t>(buffers));
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { Work(); });
}

EncodePool::~EncodePool() { Drain(); }

void EncodePool::SetSheet(int width, int height) {
  sheet_w_ = width;
  sheet_h_ = height;
  sheet_.assign(static_cast<std::size_t>(3) * width * height, 24);  // dark grey gaps
}

int EncodePool::Acquire() {
  std::unique_lock<std::mutex> lock(mu_);
  slot_free_.wait(lock, [this] { return !free_.empty(); });
  const int slot = free_.back();
  free_.pop_back();
  return slot;
}

void EncodePool::Submit(int slot, long long index, int thumb_factor, int thumb_x, int thumb_y) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    ring_[(head_ + count_) % ring_.size()] = Job{slot, index, thumb_factor, thumb_x, thumb_y};
    ++count_;
  }
  job_ready_.notify_one();
}

void EncodePool::Drain() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  job_ready_.notify_all();
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
  threads_.clear();
}

std::string EncodePool::Error() {
  std::lock_guard<std::mutex> lock(mu_);
  return error_;
}

long long EncodePool::Written() {
  std::lock_guard<std::mutex> lock(mu_);
  return written_;
}

double EncodePool::EncodeSeconds() {
  std::lock_guard<std::mutex> lock(mu_);
  return encode_s_;
}

void EncodePool::Work() {
  const std::size_t row_bytes = static_cast<std::size_t>(3) * width_;
  std::vector<unsigned char> top_down(row_bytes * height_);
  char name[64];
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mu_);
      job_ready_.wait(lock, [this] { return count_ > 0 || stop_; });
      if (count_ == 0) return;  // stopping and nothing left
      job = ring_[head_];
      head_ = (head_ + 1) % ring_.size();
      --count_;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const unsigned char* src = buffers_[job.slot].data();
    // OpenGL rows run bottom-up; PNG rows top-down.
    for (int y = 0; y < height_; ++y)
      std::memcpy(top_down.data() + row_bytes * y, src + row_bytes * (height_ - 1 - y), row_bytes);
    // Tiles of the contact sheet do not overlap, so workers draw them without a lock.
    if (job.thumb_factor > 0)
      DownscaleInto(src, width_, height_, job.thumb_factor, sheet_.data(), sheet_w_, job.thumb_x,
                    job.thumb_y);
    {
      std::lock_guard<std::mutex> lock(mu_);
      free_.push_back(job.slot);
    }
    slot_free_.notify_one();

    std::string error;
    try {
      const std::vector<unsigned char> png = EncodePng(top_down.data(), width_, height_);
      std::snprintf(name, sizeof(name), "/frame_%06lld.png", job.index);
      WriteFileAtomic(dir_ + name, std::string(png.begin(), png.end()));
    } catch (const std::exception& e) {
      error = e.what();
    }
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(mu_);
    encode_s_ += dt;
    if (error.empty())
      ++written_;
    else if (error_.empty())
      error_ = error;
  }
}

}  // namespace fb::render
