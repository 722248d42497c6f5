// The example plugin (examples/plugin_controller/, built in this tree as fb_example_plugin)
// loaded in-process: its controller joins the registry and the scenario schema, passes the
// contract, runs in a scenario, and a Slurm sweep's scripts hand it to the array's workers.
// tests/plugin/check_plugin.sh covers the same path through an install and the CLI.
#include <gtest/gtest.h>

#include <filesystem>

#include "control/contract.h"
#include "control/plugin_loader.h"
#include "control/registry.h"
#include "core/errors.h"
#include "support/suite.h"
#include "support/test_support.h"
#include "sweep/slurm.h"

namespace fb {
namespace {

const std::string kPlugin = FB_EXAMPLE_PLUGIN;

std::string Canonical() { return std::filesystem::canonical(kPlugin).string(); }

TEST(PluginLoad, JoinsTheRegistryAndTheSchemaOnce) {
  EXPECT_EQ(FindController("vd-admittance"), nullptr);
  const std::uint64_t gen = ControllerRegistryGeneration();
  EXPECT_EQ(LoadPlugin(kPlugin), std::vector<std::string>{"vd-admittance"});
  EXPECT_EQ(LoadPlugin(kPlugin), std::vector<std::string>{}) << "a second load is a no-op";
  EXPECT_EQ(ControllerRegistryGeneration(), gen + 1);
  EXPECT_EQ(LoadedPlugins(), std::vector<std::string>{Canonical()});
  const ControllerEntry* e = FindController("vd-admittance");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->origin, Canonical());
  EXPECT_NE(FindType(DefaultSchema().controllers, "vd-admittance"), nullptr);
  for (const ContractResult& r : RunContract(*e))
    EXPECT_TRUE(r.passed) << r.check << ": " << r.detail;
}

TEST(PluginLoad, ItsControllerRunsInAScenario) {
  LoadPlugin(kPlugin);
  const auto runs =
      test::RunAll(test::Load("examples/plugin_controller/plane.json", {}, {"*-vd-admittance"}));
  ASSERT_EQ(runs.size(), 1u);
  const RunResult& r = runs.begin()->second;
  EXPECT_EQ(r.outcome, Outcome::kCompleted);
  EXPECT_EQ(r.metrics["controller"]["plugin"], Canonical());
  const double overshoot = test::Metric(r, "/force_true/contact/overshoot_pct");
  std::printf("vd-admittance on the plane: overshoot %.3f %%, RMSE %.4f N\n", overshoot,
              test::Metric(r, "/force_true/tracking/rmse_N"));
  EXPECT_LT(overshoot, 5.0);
}

TEST(PluginLoad, SlurmScriptsExportThePlugins) {
  LoadPlugin(kPlugin);
  const std::string dir = test::TempDir("plugin-slurm");
  SlurmOptions opt;
  opt.exe = "/usr/bin/forcebench";
  const SlurmScripts s = WriteSlurmScripts(SweepFolder{dir}, 3, opt);
  const std::string line = "export FORCEBENCH_PLUGINS='" + Canonical() + "'\n";
  EXPECT_NE(test::ReadFile(s.array).find(line), std::string::npos) << test::ReadFile(s.array);
  EXPECT_NE(test::ReadFile(s.collect).find(line), std::string::npos);
}

TEST(PluginLoad, BadPathsNameTheFile) {
  try {
    LoadPlugin("/nonexistent/x.so");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.so: no such plugin file");
  }
  const std::string dir = test::TempDir("plugin-bad");
  test::WriteFile(dir + "/text.so", "not a library\n");
  try {
    LoadPlugins({dir});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("text.so: cannot load the plugin ("), std::string::npos)
        << e.what();
  }
  for (const std::string& p : LoadedPlugins()) EXPECT_EQ(p, Canonical()) << "only the example";
}

}  // namespace
}  // namespace fb
