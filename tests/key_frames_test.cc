// Key frames: the moments are the ticks of the metrics (the peak-force tick holds
// peak_force_N, ...); the frames are rendered from saved states, are not blank and show the tool
// and the workpiece; the series are byte-identical with key frames on and off; they can be
// turned off, stale ones are removed, and sweeps leave them off unless asked.
#include "record/key_frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "metrics/key_moments.h"
#include "plant/registry.h"
#include "record/renderer.h"
#include "runner/report.h"
#include "runner/run.h"
#include "runner/schema.h"
#include "support/image.h"
#include "support/mujoco_test.h"
#include "support/test_support.h"
#include "sweep/expand.h"
#include "sweep/sweep_file.h"

namespace fb {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Ticks of the tracker over a whole series.
std::vector<Tick> Track(const std::vector<double>& t, const std::vector<double>& f,
                        const std::vector<double>& f_d, const MetricsConfig& cfg) {
  KeyMomentTracker tr(cfg);
  for (std::size_t k = 0; k < t.size(); ++k) tr.Observe(static_cast<Tick>(k), t[k], f[k], f_d[k]);
  std::vector<Tick> out;
  for (std::size_t i = 0; i < kKeyMoments; ++i) out.push_back(tr.TickOf(static_cast<KeyMoment>(i)));
  return out;
}

TEST(KeyMoments, TicksAreThoseOfTheMetricsOnASyntheticSeries) {
  // 0.1 s ticks; contact window [0, 0.5), tracking [0.6, 1.0); a tie at the peak (0.2, 0.3 s)
  // and in the error (0.7, 0.9 s) and a NaN sample: the first of equal maxima counts, NaN never.
  MetricsConfig cfg;
  cfg.contact_threshold_N = 0.5;
  cfg.contact = Window{0.0, 0.5};
  cfg.tracking = Window{0.6, 1.0};
  cfg.period_s = 0.1;
  const std::vector<double> t = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> f = {0.0, 0.4, 12.0, 12.0, nan, 9.0, 10.5, 8.0, 10.0, 12.0};
  const std::vector<double> f_d(t.size(), 10.0);
  const std::vector<Tick> k = Track(t, f, f_d, cfg);
  const ForceMetrics m = ComputeForceMetrics(t, f, f_d, cfg);
  EXPECT_EQ(k[0], 2);  // first above 0.5 N
  EXPECT_DOUBLE_EQ(t[k[0]], m.contact.t_contact_s);
  EXPECT_EQ(k[1], 2);
  EXPECT_DOUBLE_EQ(f[k[1]], m.contact.peak_force_N);
  EXPECT_EQ(k[2], 6);  // first sample of the tracking window
  EXPECT_EQ(k[3], 7);  // |8 - 10| = |12 - 10|: the first
  EXPECT_DOUBLE_EQ(std::fabs(f[k[3]] - f_d[k[3]]), m.tracking.max_abs_err_N);
  EXPECT_EQ(k[4], 9);

  // No contact and no tracking window: those moments are absent, the end is not.
  const std::vector<double> zero(t.size(), 0.0);
  cfg.tracking = Window{2.0, 3.0};
  const std::vector<Tick> none = Track(t, zero, f_d, cfg);
  EXPECT_EQ(none[0], -1);
  EXPECT_EQ(none[2], -1);
  EXPECT_EQ(none[3], -1);
  EXPECT_EQ(none[4], 9);
}

Scenario Short(const std::string& file, const std::string& run, double duration, double track,
               const std::string& outputs = "{}") {
  const std::vector<Override> sets = {
      ParseOverride("/task/duration_s=" + std::to_string(duration)),
      ParseOverride("/task/tracking_start_s=" + std::to_string(track)),
      ParseOverride("/outputs=" + outputs)};
  return LoadScenarioFile(test::SourceDir() + "/" + file, sets, {run}).at(0);
}

RunResult RunTo(const Scenario& s, const std::string& out, bool key_frames = true) {
  RunOptions opt;
  opt.out_dir = out;
  opt.key_frames = key_frames;
  return RunScenario(s, opt);
}

class KeyFramesTest : public test::MujocoTest {};

TEST_F(KeyFramesTest, OffOnRequestAndTheSeriesIsTheSameEitherWay) {
  const Scenario s = Short("scenarios/paper-sim/plane.json", "*-dahi-exp", 1.0, 0.5);
  const std::string dir = test::TempDir("keyframes-onoff");
  const RunResult on = RunTo(s, dir + "/on");
  const RunResult off = RunTo(s, dir + "/off", false);
  ASSERT_EQ(on.outcome, Outcome::kCompleted) << on.reason;
  EXPECT_EQ(on.series.ToCsv(), off.series.ToCsv());
  EXPECT_EQ(test::ReadFile(on.dir + "/timeseries.csv"),
            test::ReadFile(off.dir + "/timeseries.csv"));
  nlohmann::ordered_json a = on.metrics, b = off.metrics;
  for (auto* m : {&a, &b}) {
    m->erase("timing");
    m->erase("key_frames");
  }
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_EQ(off.metrics["key_frames"]["status"], "off");
  EXPECT_FALSE(fs::exists(off.dir + "/key_frames"));
  EXPECT_FALSE(fs::exists(off.dir + "/contact_sheet.png"));
  if (RenderingAvailable()) {
    EXPECT_EQ(on.metrics["key_frames"]["status"], "written");
    EXPECT_TRUE(fs::exists(on.dir + "/contact_sheet.png"));
  } else {
    EXPECT_EQ(on.metrics["key_frames"]["status"], "unavailable");
  }

  // /outputs/key_frames false into the folder that has them: the old pictures go.
  const Scenario quiet =
      Short("scenarios/paper-sim/plane.json", "*-dahi-exp", 1.0, 0.5, R"({"key_frames": false})");
  const RunResult again = RunTo(quiet, dir + "/on");
  EXPECT_EQ(again.metrics["key_frames"]["status"], "off");
  EXPECT_FALSE(fs::exists(again.dir + "/key_frames"));
  EXPECT_FALSE(fs::exists(again.dir + "/contact_sheet.png"));
  fs::remove_all(dir);
}

TEST(KeyFramesSweep, OffUnlessTheSweepFileAsks) {
  auto spec = [](bool ask) {
    json j = {
        {"schema_version", 1},
        {"name", "kf"},
        {"base",
         {{{"file", test::SourceDir() + "/scenarios/paper-sim/plane.json"}, {"only", {"*-hi"}}}}}};
    if (ask) j["set"] = {{"/outputs/key_frames", true}};
    return LoadSweepJson(j, "kf.json");
  };
  const std::vector<SweepTask> plain = ExpandSweep(spec(false), 10);
  const std::vector<SweepTask> asked = ExpandSweep(spec(true), 10);
  ASSERT_EQ(plain.size(), 1u);
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_EQ(plain[0].scenario["outputs"]["key_frames"], false);
  EXPECT_EQ(asked[0].scenario["outputs"]["key_frames"], true);
}

TEST(KeyFramesCli, VersionSaysWhetherThisBuildRenders) {
  const test::CliResult r = test::RunCli("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("MuJoCo 2.2.2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(RenderingAvailable() ? "rendering: OSMesa" : "rendering: none"),
            std::string::npos)
      << r.out;
}

#if FB_HAVE_RENDER

using test::DecodePng;
using test::Image;
using test::MeanColour;
using test::StdDev;

// One run of each suite's plant and workpiece, shortened: every moment's tick is that of its
// metric, the series row at that tick holds the metric's value, and the pictures are real.
struct SuiteCase {
  const char* file;
  const char* run;
  double duration_s, tracking_start_s;
};

class KeyFramesOfSuites : public test::MujocoTest,
                          public ::testing::WithParamInterface<SuiteCase> {};

TEST_P(KeyFramesOfSuites, MomentsAreTheMetricsTicksAndFramesAreNotBlank) {
  const SuiteCase c = GetParam();
  const Scenario s = Short(c.file, c.run, c.duration_s, c.tracking_start_s);
  const std::string dir = test::TempDir("keyframes-suite");
  const RunResult r = RunTo(s, dir);
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  ASSERT_EQ(r.key_frames_status, "written") << r.key_frames_reason;
  const json m = json::parse(test::ReadFile(r.dir + "/metrics.json"));
  const json& kf = m["key_frames"];
  ASSERT_EQ(kf["frames"].size(), kKeyMoments) << kf.dump();

  const std::vector<double> t = r.series.Column("t_s"), f = r.series.Column("f_true_N"),
                            f_d = r.series.Column("f_d_N");
  const MetricsConfig cfg = MetricsConfigOf(s);
  const json& ft = m["force_true"];
  auto tick_of = [&](const char* moment) -> std::size_t {
    for (const json& e : kf["frames"])
      if (e["moment"] == moment) return e["tick"].get<std::size_t>();
    ADD_FAILURE() << "no " << moment;
    return 0;
  };
  const std::size_t contact = tick_of("first_contact"), peak = tick_of("peak_force"),
                    start = tick_of("tracking_start"), err = tick_of("largest_error"),
                    end = tick_of("end");
  // Exact: the moment's row holds the metric's value, and no earlier row reaches it.
  EXPECT_DOUBLE_EQ(t[contact], ft["contact"]["t_contact_s"].get<double>());
  EXPECT_EQ(f[peak], ft["contact"]["peak_force_N"].get<double>());
  for (std::size_t k = 0; k < peak; ++k)
    if (cfg.contact.Contains(t[k])) {
      ASSERT_LT(f[k], f[peak]) << "tick " << k;
    }
  EXPECT_TRUE(cfg.tracking.Contains(t[start]));
  EXPECT_FALSE(start > 0 && cfg.tracking.Contains(t[start - 1]));
  EXPECT_EQ(std::fabs(f[err] - f_d[err]), ft["tracking"]["max_abs_err_N"].get<double>());
  EXPECT_EQ(end, r.series.rows() - 1);
  for (const json& e : kf["frames"]) {
    const std::size_t k = e["tick"].get<std::size_t>();
    EXPECT_EQ(e["t_s"].get<double>(), t[k]);
    EXPECT_EQ(e["f_true_N"].get<double>(), f[k]);
  }

  // The files: five frames of the settings' size and the sheet, none of them blank.
  for (const json& e : kf["frames"]) {
    const std::string path = r.dir + "/" + e["file"].get<std::string>();
    ASSERT_TRUE(fs::exists(path)) << path;
    const Image im = DecodePng(test::ReadFile(path));
    EXPECT_EQ(im.w, 640u);
    EXPECT_EQ(im.h, 480u);
    EXPECT_GT(StdDev(im.rgb), 20.0) << path;
  }
  const Image sheet = DecodePng(test::ReadFile(r.dir + "/contact_sheet.png"));
  EXPECT_EQ(sheet.w, 3u * (320 + 4) + 4);
  EXPECT_GT(sheet.h, 2u * 240 + 240);
  EXPECT_GT(StdDev(sheet.rgb), 20.0);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Suites, KeyFramesOfSuites,
    ::testing::Values(SuiteCase{"scenarios/paper-sim/plane.json", "*-ahi-0.05", 1.5, 0.8},
                      SuiteCase{"scenarios/arm-sim/sine.json", "*-dahi-exp", 1.5, 0.8},
                      SuiteCase{"scenarios/paper-exp/clamped.json", "*-dahi-recip", 4.0, 2.5}),
    [](const ::testing::TestParamInfo<SuiteCase>& i) {
      return std::string(i.index == 0 ? "SliderPlane" : i.index == 1 ? "ArmSine" : "ArmTape");
    });

TEST_F(KeyFramesTest, ASavedStateRendersAsTheLiveOneAndShowsToolAndWorkpiece) {
  // The slider pressed onto its plate: the key frame of a snapshot of that state (restored into
  // scratch data, mj_forward) against a frame rendered from the live data.
  const Scenario s = Short("scenarios/paper-sim/plane.json", "*-hi", 0.3, 0.1);
  std::unique_ptr<Plant> plant = MakePlant(s);
  plant->Reset();
  for (Tick k = 0; k < 100; ++k) plant->Advance(k, 0.0, -0.0075, PathState{});
  ASSERT_GT(plant->Read().f_true_N, 10.0);
  StateSnapshot snap(plant->model());
  snap.Save(plant->data());

  FrameSettings fs;
  fs.controller = "hi";
  const FrameText text{0.4, plant->Read().f_true_N, 30.0, std::nan("")};
  const KeyFrames kf = RenderKeyFrames(
      plant->model(), "slider.xml", fs, {KeyFrameSource{KeyMoment::kPeakForce, 100, text, &snap}},
      ForceTrace{{0.0, 0.4}, {0.0, text.f_true_N}, {30.0, 30.0}}, SheetCaption{"t", {}});
  ASSERT_EQ(kf.frames.size(), 1u);
  const Image key = DecodePng(kf.frames[0].png);
  ASSERT_EQ(key.rgb.size(), 640u * 480u * 3u);

  const std::string dir = test::TempDir("keyframes-live");
  FrameRecorder rec(plant->model(), "slider.xml", fs, s.period_s(), 1, dir + "/frames");
  std::vector<unsigned char> live;
  // The same overlay text as the key frame's, so only the scene could differ.
  rec.RenderTo(plant->data(), text, &live);
  ASSERT_EQ(live.size(), key.rgb.size());
  // Outside the overlay (top-left text) the two are the same picture: mean difference below 1
  // grey level of 255.
  double diff = 0;
  std::size_t n = 0;
  for (int y = 160; y < 480; ++y)
    for (int x = 0; x < 640; ++x, ++n)
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = 3 * (static_cast<std::size_t>(y) * 640 + x) + k;
        diff += std::fabs(static_cast<double>(key.rgb[i]) - live[i]);
      }
  EXPECT_LT(diff / (3.0 * n), 1.0);

  // The plate (orange) and the flange (blue), projected with the camera, show their colours.
  const mjModel* m = plant->model();
  const mjData* d = plant->data();
  auto look = [&](const char* geom, double u) {
    double col = -1, row = -1;
    test::GeomPixel(rec, m, d, geom, u, &col, &row);
    return MeanColour(key.rgb, 640, static_cast<int>(col), static_cast<int>(row), 2);
  };
  const std::vector<double> plate = look("plate_seg0", 0.6), flange = look("flange", 0.0);
  EXPECT_GT(plate[0], plate[2] + 60) << "plate not orange";
  EXPECT_GT(flange[2], flange[0] + 60) << "flange not blue";
  fs::remove_all(dir);
}

#endif  // FB_HAVE_RENDER

}  // namespace
}  // namespace fb
