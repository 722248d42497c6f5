// Off-screen frames: rendering never changes the simulation; frames are not blank,
// show the tool and the workpiece, and are the same bytes twice; bad settings fail by message;
// a build without OSMesa says why it cannot render.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/errors.h"
#include "plant/registry.h"
#include "record/renderer.h"
#include "runner/run.h"
#include "runner/schema.h"
#include "scenario/scenario.h"
#include "support/image.h"
#include "support/mujoco_test.h"
#include "support/test_support.h"

namespace fb {
namespace {

class RenderTest : public test::MujocoTest {};
class RenderErrorsTest : public test::MujocoTest {};

namespace fs = std::filesystem;

const char* const kPlane = "scenarios/paper-sim/plane.json";

// A short HI run on the plane: 0.3 s, tracking from 0.1 s. outputs: JSON for /outputs.
Scenario ShortPlane(const std::string& outputs = "{}") {
  const std::vector<Override> sets = {ParseOverride("/task/duration_s=0.3"),
                                      ParseOverride("/task/tracking_start_s=0.1"),
                                      ParseOverride("/outputs=" + outputs)};
  return LoadScenarioFile(test::SourceDir() + "/" + kPlane, sets, {"*-hi"}).at(0);
}

#define EXPECT_THROWS_MESSAGE(stmt, part)                                         \
  do {                                                                            \
    try {                                                                         \
      stmt;                                                                       \
      ADD_FAILURE() << "no exception; expected one saying: " << (part);           \
    } catch (const InputError& e) {                                               \
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what(); \
    }                                                                             \
  } while (0)

TEST(FrameSchedule, FrameTimesComeFromTheTickCount) {
  // 20 frames/s at T = 4 ms: a frame every 12.5 ticks, rounded to the nearest tick.
  EXPECT_EQ(FrameTick(0, 20, 0.004), 0);
  EXPECT_EQ(FrameTick(1, 20, 0.004), 13);
  EXPECT_EQ(FrameTick(2, 20, 0.004), 25);
  EXPECT_EQ(FramesIn(75, 20, 0.004), 6);  // ticks 0, 13, 25, 38, 50, 63
  EXPECT_EQ(FramesIn(76, 20, 0.004), 7);  // ... and 75
  EXPECT_EQ(FramesIn(75, 250, 0.004), 75);
  EXPECT_EQ(FramesIn(0, 20, 0.004), 0);
  // Ten simulated hours in: still exactly on the tick grid, no drift from accumulation.
  EXPECT_EQ(FrameTick(720000, 20, 0.004), 9000000);
}

#if FB_HAVE_RENDER

using test::Image;
using test::MeanColour;
using test::ReadPng;

RunResult RunTo(const Scenario& s, const std::string& out, bool frames) {
  RunOptions opt;
  opt.out_dir = out;
  opt.frames = frames;
  return RunScenario(s, opt);
}

TEST_F(RenderTest, NeverChangesTheSimulation) {
  // A frame at every tick: the most chances for rendering to disturb anything.
  const Scenario s = ShortPlane(R"({"frames_per_s": 250})");
  const std::string dir = test::TempDir("render-sim");
  const RunResult plain = RunTo(s, dir + "/plain", false);
  const RunResult framed = RunTo(s, dir + "/framed", true);
  ASSERT_EQ(plain.outcome, Outcome::kCompleted) << plain.reason;
  EXPECT_EQ(framed.frames_written, 75);
  EXPECT_EQ(plain.series.ToCsv(), framed.series.ToCsv());
  EXPECT_EQ(test::ReadFile(plain.dir + "/timeseries.csv"),
            test::ReadFile(framed.dir + "/timeseries.csv"));
  // Every metric but timing and what frames were written is the same.
  nlohmann::ordered_json a = plain.metrics, b = framed.metrics;
  a.erase("timing");
  b.erase("timing");
  b["context"].erase("frames");
  EXPECT_EQ(a.dump(), b.dump());
  // The frames context: how many; their timing: the end-to-end rate (a value, never a gate).
  EXPECT_EQ(framed.metrics["context"]["frames"]["frames_written"].get<long long>(), 75);
  EXPECT_GT(framed.metrics["timing"]["frames"]["end_to_end_frames_per_s"].get<double>(), 0.0);
  EXPECT_FALSE(plain.metrics["context"].contains("frames"));
  EXPECT_FALSE(plain.metrics["timing"].contains("frames"));
  fs::remove_all(dir);
}

TEST_F(RenderTest, FramesShowTheToolAndTheWorkpiece) {
  // The plant pressed onto its plate, rendered by the side camera at the default size.
  const Scenario s = ShortPlane();
  std::unique_ptr<Plant> plant = MakePlant(s);
  plant->Reset();
  for (Tick k = 0; k < 100; ++k) plant->Advance(k, 0.0, -0.0075, PathState{});
  ASSERT_GT(plant->Read().f_true_N, 10.0);
  const std::string dir = test::TempDir("render-view");
  FrameSettings fs;
  fs.controller = "hi";
  FrameRecorder rec(plant->model(), "slider.xml", fs, s.period_s(), 1, dir + "/frames");
  std::vector<unsigned char> rgb;
  rec.RenderTo(plant->data(), FrameText{0.4, 30.0, 30.0, 0.0}, &rgb);
  ASSERT_EQ(rgb.size(), 640u * 480u * 3u);

  // Not blank: many distinct grey levels, real spread.
  double mean = 0, sq = 0;
  for (unsigned char v : rgb) mean += v;
  mean /= rgb.size();
  for (unsigned char v : rgb) sq += (v - mean) * (v - mean);
  EXPECT_GT(std::sqrt(sq / rgb.size()), 20.0);

  // Each part, projected with the camera, lands well inside the frame and shows its own
  // colour there: the orange plate, the blue flange; the roller is not background.
  const mjModel* m = plant->model();
  const mjData* d = plant->data();
  const std::vector<double> bg = MeanColour(rgb, 640, 630, 10, 3);  // top-right corner: sky
  // A point inside geom at fraction u of its half-size along x from its centre.
  auto look = [&](const char* geom, double u) {
    double col = -1, row = -1;
    test::GeomPixel(rec, m, d, geom, u, &col, &row);
    EXPECT_GT(col, 40);
    EXPECT_LT(col, 600);
    EXPECT_GT(row, 40);
    EXPECT_LT(row, 440);
    return MeanColour(rgb, 640, static_cast<int>(col), static_cast<int>(row), 2);
  };
  // The plate off its centre, where the roller and the mount do not cover it.
  const std::vector<double> plate = look("plate_seg0", 0.6), flange = look("flange", 0.0),
                            roller = look("roller", 0.0);
  EXPECT_GT(plate[0], plate[2] + 60) << "plate not orange";
  EXPECT_GT(flange[2], flange[0] + 60) << "flange not blue";
  double diff = 0;
  for (int k = 0; k < 3; ++k) diff += std::fabs(roller[k] - bg[k]);
  EXPECT_GT(diff, 30.0) << "the roller looks like the background";
  fs::remove_all(dir);
}

TEST_F(RenderTest, TheOverlayWritesText) {
  const Scenario s = ShortPlane();
  std::unique_ptr<Plant> plant = MakePlant(s);
  plant->Reset();
  const std::string dir = test::TempDir("render-overlay");
  // Bright pixels in the top-left corner (over the black sky) only come from the text.
  auto bright = [&](bool overlay) {
    FrameSettings fs;
    fs.overlay = overlay;
    FrameRecorder rec(plant->model(), "slider.xml", fs, s.period_s(), 1, dir + "/frames");
    std::vector<unsigned char> rgb;
    rec.RenderTo(plant->data(), FrameText{0.25, 29.5, 30.0, 0.0123}, &rgb);
    int n = 0;
    for (int y = 0; y < 110; ++y)
      for (int x = 0; x < 220; ++x) n += rgb[3 * (y * 640 + x)] > 200;
    return n;
  };
  EXPECT_GT(bright(true), 200);
  EXPECT_EQ(bright(false), 0);
  fs::remove_all(dir);
}

TEST_F(RenderTest, SmokeRunWritesFramesAndTheSameBytesTwice) {
  const Scenario s = ShortPlane();
  const std::string dir = test::TempDir("render-smoke");
  const RunResult a = RunTo(s, dir + "/a", true);
  const RunResult b = RunTo(s, dir + "/b", true);
  ASSERT_EQ(a.outcome, Outcome::kCompleted) << a.reason;
  ASSERT_EQ(a.frames_written, 6);  // 0.3 s at 20 frames/s
  for (int i = 0; i < 6; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "/frames/frame_%06d.png", i);
    const Image im = ReadPng(a.dir + name);
    ASSERT_EQ(im.w, 640u);
    ASSERT_EQ(im.h, 480u);
    EXPECT_EQ(test::ReadFile(a.dir + name), test::ReadFile(b.dir + name)) << name;
  }
  EXPECT_FALSE(fs::exists(a.dir + "/frames/frame_000006.png"));
  const Image sheet = ReadPng(a.dir + "/frames/contact_sheet.png");
  EXPECT_GT(sheet.w, 640u);  // 3 x 2 tiles of 320 x 240
  EXPECT_GT(sheet.h, 480u);
  EXPECT_EQ(test::ReadFile(a.dir + "/frames/contact_sheet.png"),
            test::ReadFile(b.dir + "/frames/contact_sheet.png"));
  // No half-written file is ever left.
  for (const auto& e : fs::directory_iterator(a.dir + "/frames"))
    EXPECT_EQ(e.path().extension(), ".png") << e.path();
  fs::remove_all(dir);
}

TEST_F(RenderTest, AShorterRunRemovesTheFramesOfALongerOne) {
  const std::string dir = test::TempDir("render-stale");
  RunTo(ShortPlane(R"({"frames_per_s": 40})"), dir, true);
  ASSERT_TRUE(fs::exists(dir + "/sim-slider-plane-hi/frames/frame_000011.png"));
  const RunResult r = RunTo(ShortPlane(), dir, true);
  EXPECT_EQ(r.frames_written, 6);
  EXPECT_FALSE(fs::exists(r.dir + "/frames/frame_000006.png"));
  fs::remove_all(dir);
}

TEST_F(RenderErrorsTest, UnknownCameraName) {
  const Scenario s = ShortPlane();
  std::unique_ptr<Plant> plant = MakePlant(s);
  const std::string dir = test::TempDir("render-err");
  FrameSettings fs;
  fs.camera = "overhead";
  EXPECT_THROWS_MESSAGE(FrameRecorder(plant->model(), "slider.xml", fs, 0.004, 10, dir),
                        "/outputs/frames_camera: the model slider.xml has no camera named "
                        "\"overhead\"; its cameras: side, contact");
  // From a scenario the run refuses it before simulating, naming the file and the same path.
  EXPECT_THROWS_MESSAGE(
      RunTo(ShortPlane(R"({"frames": true, "frames_camera": "overhead"})"), dir, false),
      ": /outputs/frames_camera: the model slider.xml has no camera named "
      "\"overhead\"");
  fs::remove_all(dir);
}

TEST_F(RenderErrorsTest, FrameLargerThanTheOffscreenBuffer) {
  const std::string dir = test::TempDir("render-err");
  // slider.xml declares a 1280 x 960 off-screen buffer.
  EXPECT_THROWS_MESSAGE(
      RunTo(ShortPlane(R"({"frames": true, "frames_width_px": 1920})"), dir, false),
      "/outputs/frames_width_px: 1920 px is larger than the off-screen buffer "
      "of slider.xml, 1280 x 960 px");
  EXPECT_THROWS_MESSAGE(
      RunTo(ShortPlane(R"({"frames": true, "frames_height_px": 1080})"), dir, false),
      "/outputs/frames_height_px: 1080 px is larger than the off-screen buffer");
  // The largest frame the buffer holds renders.
  const RunResult r =
      RunTo(ShortPlane(R"({"frames_per_s": 5, "frames_width_px": 1280, "frames_height_px": 960})"),
            dir, true);
  EXPECT_EQ(r.frames_written, 2);
  EXPECT_EQ(ReadPng(r.dir + "/frames/frame_000000.png").w, 1280u);
  fs::remove_all(dir);
}

TEST_F(RenderErrorsTest, MoreThanOneFramePerTick) {
  const std::string dir = test::TempDir("render-err");
  EXPECT_THROWS_MESSAGE(RunTo(ShortPlane(R"({"frames_per_s": 500})"), dir, true),
                        "/outputs/frames_per_s: 500");
  fs::remove_all(dir);
}

TEST_F(RenderErrorsTest, UnwritableFramesFolder) {
  const std::string dir = test::TempDir("render-err");
  // A file where the frames folder should go: nothing can be created there, even as root.
  fs::create_directories(dir + "/sim-slider-plane-hi");
  test::WriteFile(dir + "/sim-slider-plane-hi/frames", "not a folder");
  EXPECT_THROWS_MESSAGE(RunTo(ShortPlane(), dir, true), "/frames: cannot create the frames folder");
  // The CLI turns it into one sentence and exit code 2.
  const auto r =
      test::RunCli(std::string("run ") + kPlane + " --only '*-hi' --set /task/duration_s=0.3 " +
                   "--set /task/tracking_start_s=0.1 --frames -q --out '" + dir + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot create the frames folder"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

TEST(RenderCli, VideoWithAndWithoutFfmpeg) {
  const std::string dir = test::TempDir("render-video");
  const std::string args = std::string("run ") + kPlane +
                           " --only '*-hi' --set /task/duration_s=0.3 "
                           "--set /task/tracking_start_s=0.1 --video -q --out '" +
                           dir + "'";
  const std::string run_dir = dir + "/sim-slider-plane-hi";
  // Without ffmpeg on PATH: a clear note, exit 0, the frames still there.
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (dir + "/no-such-bin").c_str(), 1);
  const auto no = test::RunCli(args);
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(no.exit_code, 0) << no.err;
  EXPECT_NE(no.err.find("ffmpeg was not found on PATH"), std::string::npos) << no.err;
  EXPECT_TRUE(fs::exists(run_dir + "/frames/frame_000005.png"));
  EXPECT_FALSE(fs::exists(run_dir + "/video.mp4"));
  EXPECT_NE(test::ReadFile(run_dir + "/run.log").find("ffmpeg was not found"), std::string::npos);
  // With ffmpeg (when it is installed): video.mp4, named in metrics.json.
  if (system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg not installed";
  const auto yes = test::RunCli(args);
  EXPECT_EQ(yes.exit_code, 0) << yes.err;
  EXPECT_GT(fs::file_size(run_dir + "/video.mp4"), 1000u);
  EXPECT_FALSE(fs::exists(run_dir + "/video.mp4.tmp"));
  const auto m = nlohmann::json::parse(test::ReadFile(run_dir + "/metrics.json"));
  EXPECT_EQ(m["context"]["frames"]["video"], "video.mp4");
  fs::remove_all(dir);
}

#else  // !FB_HAVE_RENDER

TEST(RenderUnavailable, FramesSayWhyTheyCannotRender) {
  EXPECT_FALSE(RenderingAvailable());
  const std::string dir = test::TempDir("render-none");
  RunOptions opt;
  opt.out_dir = dir;
  opt.frames = true;
  EXPECT_THROWS_MESSAGE(RunScenario(ShortPlane(), opt), "built without off-screen rendering");
  const auto r = test::RunCli(std::string("run ") + kPlane +
                              " --only '*-hi' --set /task/duration_s=0.3 "
                              "--set /task/tracking_start_s=0.1 --frames -q --out '" +
                              dir + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("built without off-screen rendering"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

#endif  // FB_HAVE_RENDER

}  // namespace
}  // namespace fb
