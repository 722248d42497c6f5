// The documentation stays true to the code: the scenario reference is regenerated from the
// parameter declarations and must match the committed file; README commands exist.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_support.h"

namespace fb {
namespace {

TEST(Docs, ScenarioReferenceMatchesTheCode) {
  const auto r = test::RunCli("list --markdown");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string committed = test::ReadFile(test::SourceDir() + "/docs/scenario-reference.md");
  EXPECT_EQ(r.out, committed) << "docs/scenario-reference.md is stale: regenerate it with\n"
                                 "  build/forcebench list --markdown > docs/scenario-reference.md";
}

TEST(Docs, ReadmeCommandsExist) {
  const std::string readme = test::ReadFile(test::SourceDir() + "/README.md");
  for (const char* cmd : {"bash scripts/main.sh", "bash scripts/test.sh"}) {
    EXPECT_NE(readme.find(cmd), std::string::npos) << cmd;
    const std::string script = std::string(cmd).substr(5);
    EXPECT_TRUE(std::filesystem::exists(test::SourceDir() + "/" + script)) << script;
  }
  EXPECT_NE(test::ReadFile(test::SourceDir() + "/.ci/run").find("scripts/test.sh"),
            std::string::npos);
}

}  // namespace
}  // namespace fb
