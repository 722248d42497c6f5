// Rendering and PNG-encoding speed (target: >= 20 frames/s end to end at 640x480) and what key
// frames cost a suite:
//   build/bench/render_bench --benchmark_filter=KeyFramesCost
//   build/bench/render_bench                       all benchmarks
//   build/bench/render_bench --benchmark_filter=EndToEnd
// BM_EndToEnd is the number that counts: a real run writing a frame at every control tick,
// simulation + rendering + encoding + atomic writes, frames per second of wall time.
#include <benchmark/benchmark.h>
#include <lodepng.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "plant/registry.h"
#include "record/renderer.h"
#include "runner/run.h"
#include "runner/schema.h"

namespace {

const std::string kPlane = std::string(FB_SOURCE_DIR) + "/scenarios/paper-sim/plane.json";

fb::Scenario PlaneHi(std::vector<fb::Override> overrides = {}) {
  return fb::LoadScenarioFile(kPlane, overrides, {"*-hi"}).at(0);
}

std::string BenchDir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() / ("forcebench-bench-" + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// A slider plant pressed onto its plate (about 30 N), so the frame shows a contact.
std::unique_ptr<fb::Plant> PressedPlant(const fb::Scenario& s) {
  std::unique_ptr<fb::Plant> p = fb::MakePlant(s);
  p->Reset();
  for (fb::Tick k = 0; k < 100; ++k) p->Advance(k, 0.0, -0.0075, fb::PathState{});
  return p;
}

fb::FrameSettings Settings640() {
  fb::FrameSettings fs;
  fs.controller = "hi (paper-sim)";
  return fs;
}

void BM_RenderFrame(benchmark::State& state) {
  const fb::Scenario s = PlaneHi();
  auto plant = PressedPlant(s);
  fb::FrameSettings fs = Settings640();
  fs.width_px = static_cast<int>(state.range(0));
  fs.height_px = static_cast<int>(state.range(1));
  fb::FrameRecorder rec(plant->model(), "slider.xml", fs, s.period_s(), 1, BenchDir("render"));
  std::vector<unsigned char> rgb;
  for (auto _ : state) rec.RenderTo(plant->data(), fb::FrameText{0.4, 30.0, 30.0, 0.0}, &rgb);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)
    ->Args({640, 480})
    ->Args({1280, 960})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// lodepng settings compared on one real frame. Variant 0 is lodepng's defaults; the others
// change what the comment says. forcebench's EncodePngFast is measured as variant -1.
struct PngVariant {
  const char* what;
  bool auto_convert;
  LodePNGFilterStrategy filter;
  unsigned use_lz77, windowsize, lazymatching;
};
const PngVariant kVariants[] = {
    {"defaults (minsum filter, window 2048, lazy)", true, LFS_MINSUM, 1, 2048, 1},
    {"RGB fixed, minsum", false, LFS_MINSUM, 1, 2048, 1},
    {"RGB fixed, filter none", false, LFS_ZERO, 1, 2048, 1},
    {"RGB fixed, filter none, no lazy matching", false, LFS_ZERO, 1, 2048, 0},
    {"RGB fixed, filter none, window 512, no lazy", false, LFS_ZERO, 1, 512, 0},
    {"RGB fixed, filter up, window 512, no lazy", false, LFS_TWO, 1, 512, 0},
    {"RGB fixed, filter none, Huffman only", false, LFS_ZERO, 0, 2048, 0},
};

std::vector<unsigned char> EncodeWith(int variant, const std::vector<unsigned char>& rgb, int w,
                                      int h) {
  if (variant < 0) return fb::EncodePngFast(rgb.data(), w, h);
  const PngVariant& v = kVariants[variant];
  LodePNGState st;
  lodepng_state_init(&st);
  st.info_raw.colortype = LCT_RGB;
  st.info_raw.bitdepth = 8;
  st.encoder.auto_convert = v.auto_convert ? 1 : 0;
  if (!v.auto_convert) {
    st.info_png.color.colortype = LCT_RGB;
    st.info_png.color.bitdepth = 8;
  }
  st.encoder.filter_strategy = v.filter;
  st.encoder.zlibsettings.use_lz77 = v.use_lz77;
  st.encoder.zlibsettings.windowsize = v.windowsize;
  st.encoder.zlibsettings.lazymatching = v.lazymatching;
  unsigned char* out = nullptr;
  size_t size = 0;
  lodepng_encode(&out, &size, rgb.data(), static_cast<unsigned>(w), static_cast<unsigned>(h), &st);
  lodepng_state_cleanup(&st);
  std::vector<unsigned char> png(out, out + size);
  std::free(out);
  return png;
}

void BM_EncodePng(benchmark::State& state) {
  const fb::Scenario s = PlaneHi();
  auto plant = PressedPlant(s);
  const fb::FrameSettings fs = Settings640();
  fb::FrameRecorder rec(plant->model(), "slider.xml", fs, s.period_s(), 1, BenchDir("encode"));
  std::vector<unsigned char> rgb;
  rec.RenderTo(plant->data(), fb::FrameText{0.4, 30.0, 30.0, 0.0}, &rgb);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<unsigned char> png =
        EncodeWith(static_cast<int>(state.range(0)), rgb, fs.width_px, fs.height_px);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1000.0;
  const int v = static_cast<int>(state.range(0));
  state.SetLabel(v < 0 ? "forcebench EncodePngFast" : kVariants[v].what);
}
BENCHMARK(BM_EncodePng)
    ->ArgName("variant")
    ->DenseRange(-1, static_cast<int>(sizeof(kVariants) / sizeof(kVariants[0])) - 1)
    ->Unit(benchmark::kMillisecond);

// The frame pipeline alone on one state: render on this thread, encode and write on
// range(0) worker threads; frames per second of wall time.
void BM_CapturePipeline(benchmark::State& state) {
  const fb::Scenario s = PlaneHi();
  auto plant = PressedPlant(s);
  fb::FrameSettings fs = Settings640();
  fs.encoder_threads = static_cast<int>(state.range(0));
  fs.fps = 250.0;
  const std::string dir = BenchDir("pipeline");
  long long frames = 0;
  for (auto _ : state) {
    fb::FrameRecorder rec(plant->model(), "slider.xml", fs, s.period_s(), 50, dir);
    for (fb::Tick k = 0; k < 50; ++k)
      if (rec.Due(k)) rec.Capture(plant->data(), fb::FrameText{0.004 * k, 30.0, 30.0, 0.0});
    frames += rec.Finish().frames_written;
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CapturePipeline)
    ->ArgName("encoders")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(2);

// A real run (plane, HI) with a 640x480 frame at every control tick (250 per simulated
// second): frames per second of wall time, end to end.
void BM_EndToEnd(benchmark::State& state) {
  fb::Scenario s = PlaneHi({fb::ParseOverride("/task/duration_s=0.4"),
                            fb::ParseOverride("/task/tracking_start_s=0.2"),
                            fb::ParseOverride("/outputs/frames_per_s=250")});
  fb::RunOptions opt;
  opt.out_dir = BenchDir("e2e");
  opt.frames = true;
  long long frames = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    const fb::RunResult r = fb::RunScenario(s, opt);
    frames += r.frames_written;
    seconds += r.metrics["timing"]["frames"]["wall_time_s"].get<double>();
  }
  state.counters["frames_per_s"] = seconds > 0 ? frames / seconds : 0.0;
  state.counters["frames"] = static_cast<double>(frames) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_EndToEnd)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();

// What key frames add to a suite's wall time (target: <= 10 % on the tape suite):
// each run of the suite with key frames off and on, interleaved (the order alternating per
// round), Prepare + Simulate + WriteResult each. Counters: the suite's wall seconds off and on,
// key_frames_pct = on/off - 1 (min and median over rounds), and the same from process CPU time
// (user + system, all threads: rendering's encoders included), which a shared machine disturbs
// less. Arg: 0 paper-sim (15 slider runs), 1 arm-sim (15 arm runs), 2 paper-exp (one run per
// support, DAHI exp: the tape suite's 15 runs all last 50 s, so three stand for it).
double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void BM_KeyFramesCost(benchmark::State& state) {
  const std::string root = std::string(FB_SOURCE_DIR) + "/scenarios/";
  std::vector<fb::Scenario> suite;
  const int which = static_cast<int>(state.range(0));
  for (const char* f : {"plane.json", "slope.json", "sine.json"}) {
    if (which == 2) break;
    const std::string file = root + (which == 0 ? "paper-sim/" : "arm-sim/") + f;
    for (fb::Scenario& sc : fb::LoadScenarioFile(file, {}, {})) suite.push_back(std::move(sc));
  }
  if (which == 2)
    for (const char* f : {"clamped.json", "elastic.json", "moving_elastic.json"})
      suite.push_back(fb::LoadScenarioFile(root + "paper-exp/" + f, {}, {"*-dahi-exp"}).at(0));
  const std::string dir = BenchDir("keyframes");
  std::vector<double> wall_pct, cpu_pct;
  double wall_off = 0, wall_on = 0;
  int round = 0;
  for (auto _ : state) {
    double w[2] = {0, 0}, c[2] = {0, 0};
    for (const fb::Scenario& sc : suite)
      for (int j = 0; j < 2; ++j) {
        const int on = (j + round) % 2;
        fb::RunOptions opt;
        opt.out_dir = dir + (on ? "/on" : "/off");
        opt.key_frames = on == 1;
        const double c0 = CpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        fb::RunScenario(sc, opt);
        w[on] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        c[on] += CpuSeconds() - c0;
      }
    wall_pct.push_back(100.0 * (w[1] / w[0] - 1.0));
    cpu_pct.push_back(100.0 * (c[1] / c[0] - 1.0));
    wall_off += w[0];
    wall_on += w[1];
    ++round;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["runs"] = static_cast<double>(suite.size());
  state.counters["suite_wall_off_s"] = wall_off / n;
  state.counters["suite_wall_on_s"] = wall_on / n;
  state.counters["key_frames_pct_min"] = *std::min_element(wall_pct.begin(), wall_pct.end());
  state.counters["key_frames_pct_median"] = Median(wall_pct);
  state.counters["key_frames_cpu_pct_min"] = *std::min_element(cpu_pct.begin(), cpu_pct.end());
  state.counters["key_frames_cpu_pct_median"] = Median(cpu_pct);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_KeyFramesCost)
    ->ArgName("suite")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(3)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
