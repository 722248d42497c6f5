// The documentation stays true to the code: the scenario reference is regenerated from the
// parameter declarations and must match the committed file; README commands exist.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>

#include "support/test_support.h"

namespace fb {
namespace {

TEST(Docs, ScenarioReferenceMatchesTheCode) {
  const auto r = test::RunCli("list --reference");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string committed = test::ReadFile(test::SourceDir() + "/docs/reference/scenario.md");
  EXPECT_EQ(r.out, committed) << "docs/reference/scenario.md is stale: regenerate with\n"
                                 "  bash scripts/make_docs_reference.sh";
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
  // Every script the README names exists.
  for (size_t p = readme.find("scripts/"); p != std::string::npos;
       p = readme.find("scripts/", p + 1)) {
    size_t e = p + 8;
    while (e < readme.size() && (std::isalnum(static_cast<unsigned char>(readme[e])) ||
                                 readme[e] == '_' || readme[e] == '.'))
      ++e;
    const std::string path = readme.substr(p, e - p);
    if (path.size() > 3 &&
        (path.substr(path.size() - 3) == ".sh" || path.substr(path.size() - 3) == ".py")) {
      EXPECT_TRUE(std::filesystem::exists(test::SourceDir() + "/" + path)) << path;
    }
  }
}

}  // namespace
}  // namespace fb
