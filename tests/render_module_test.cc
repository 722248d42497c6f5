// The rendering module: a run without frames or key frames never maps it (nor
// OSMesa); a module that is missing or cannot be opened gives one clear message: key frames
// "unavailable" with the reason, frames asked for an input error (exit 2), --version
// "rendering: none (why)". ctest runs each case in its own process, so "not yet opened" holds
// at the start of each.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "record/renderer.h"
#include "runner/run.h"
#include "runner/schema.h"
#include "scenario/scenario.h"
#include "support/mujoco_test.h"
#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;

class RenderModuleTest : public test::MujocoTest {};

const char* const kPlane = "scenarios/paper-sim/plane.json";

// True when this process has a file whose path contains part mapped.
bool Mapped(const std::string& part) {
  return test::ReadFile("/proc/self/maps").find(part) != std::string::npos;
}

TEST_F(RenderModuleTest, ARunWithoutFramesNeverOpensTheModule) {
  ASSERT_FALSE(Mapped("libforcebench_render")) << "opened before any run";
  const std::vector<Override> sets = {ParseOverride("/task/duration_s=0.3"),
                                      ParseOverride("/task/tracking_start_s=0.1")};
  const Scenario s = LoadScenarioFile(test::SourceDir() + "/" + kPlane, sets, {"*-hi"}).at(0);
  const std::string dir = test::TempDir("module-off");
  RunOptions opt;
  opt.out_dir = dir;
  opt.key_frames = false;  // as every sweep task runs
  const RunResult r = RunScenario(s, opt);
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_EQ(r.key_frames_status, "off");
  EXPECT_TRUE(fs::exists(dir + "/" + s.name + "/metrics.json"));
  EXPECT_FALSE(Mapped("libforcebench_render"));
  EXPECT_FALSE(Mapped("libOSMesa"));
  EXPECT_FALSE(Mapped("libLLVM"));
  // Asking whether the process can render opens it (in a build with rendering).
  if (RenderingAvailable()) {
    EXPECT_TRUE(Mapped("libforcebench_render"));
    EXPECT_TRUE(Mapped("libOSMesa"));
  } else {
    EXPECT_FALSE(FB_HAVE_RENDER) << RenderingUnavailableReason();
    EXPECT_EQ(RenderingUnavailableReason(), "this build has no off-screen rendering (OSMesa)");
  }
  fs::remove_all(dir);
}

#if FB_HAVE_RENDER

const std::string kShort =
    std::string("run ") + kPlane +
    " --only '*-hi' --set /task/duration_s=0.3 --set /task/tracking_start_s=0.1";

// How often part occurs in s.
std::size_t Count(const std::string& s, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + 1)) ++n;
  return n;
}

// The CLI with FORCEBENCH_RENDER_MODULE naming module; checks the three messages.
void ExpectUnavailable(const std::string& module, const std::string& says) {
  const std::string env = "FORCEBENCH_RENDER_MODULE='" + module + "'";
  const std::string dir = test::TempDir("module-missing");
  const std::string run_dir = dir + "/sim-slider-plane-hi";

  // Key frames (the default): the run stands, the key frames are "unavailable" and say why.
  const auto key = test::RunCli(kShort + " --out '" + dir + "'", env);
  EXPECT_EQ(key.exit_code, 0) << key.err;
  const auto m = nlohmann::json::parse(test::ReadFile(run_dir + "/metrics.json"));
  EXPECT_EQ(m["key_frames"]["status"], "unavailable");
  const std::string reason = m["key_frames"]["reason"];
  EXPECT_EQ(reason.rfind("the rendering module cannot be loaded: ", 0), 0u) << reason;
  EXPECT_NE(reason.find(says), std::string::npos) << reason;
  EXPECT_FALSE(fs::exists(run_dir + "/contact_sheet.png"));
  // ... said once on stderr for all the runs.
  EXPECT_EQ(Count(key.err, "forcebench: the rendering module cannot be loaded: "), 1u) << key.err;

  // Frames asked for: one line, exit 2, nothing written that looks complete.
  fs::remove_all(dir);
  const auto frames = test::RunCli(kShort + " --frames -q --out '" + dir + "'", env);
  EXPECT_EQ(frames.exit_code, 2) << frames.err;
  EXPECT_NE(frames.err.find("/outputs/frames: the rendering module cannot be loaded: "),
            std::string::npos)
      << frames.err;
  EXPECT_NE(frames.err.find(says), std::string::npos) << frames.err;
  EXPECT_EQ(Count(frames.err, "\n"), 1u) << frames.err;
  EXPECT_FALSE(fs::exists(run_dir + "/metrics.json"));

  const auto version = test::RunCli("--version", env);
  EXPECT_EQ(version.exit_code, 0) << version.err;
  EXPECT_NE(version.out.find("rendering: none (the rendering module cannot be loaded: "),
            std::string::npos)
      << version.out;
  fs::remove_all(dir);
}

TEST(RenderModuleCli, AMissingModuleSaysWhichFile) {
  ExpectUnavailable("/nonexistent/libforcebench_render.so", "/nonexistent/libforcebench_render.so");
}

TEST(RenderModuleCli, AFileThatIsNoModuleSaysWhy) {
  const std::string dir = test::TempDir("module-broken");
  const std::string bogus = dir + "/libforcebench_render.so";
  std::ofstream(bogus) << "not a shared object\n";
  ExpectUnavailable(bogus, bogus);
  fs::remove_all(dir);
}

TEST(RenderModuleCli, TheBuiltModuleIsFoundWithoutHelp) {
  const auto version = test::RunCli("--version", "env -u FORCEBENCH_RENDER_MODULE");
  EXPECT_EQ(version.exit_code, 0) << version.err;
  EXPECT_NE(version.out.find("rendering: OSMesa)"), std::string::npos) << version.out;
}

#endif  // FB_HAVE_RENDER

}  // namespace
}  // namespace fb
