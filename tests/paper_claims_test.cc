// The paper's simulation claims 1-5 on the slider suite scenarios/paper-sim/,
// stated as data in scenarios/paper-sim/claims.json and evaluated by the regression gate. The
// suite is simulated once (ctest runs this binary as one test).
#include <gtest/gtest.h>

#include "support/suite.h"

namespace fb {
namespace {

class PaperSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runs_ = new std::map<std::string, RunResult>();
    for (const char* s : {"plane", "slope", "sine"}) {
      auto r = test::RunAll(test::Load(std::string("scenarios/paper-sim/") + s + ".json"));
      runs_->insert(r.begin(), r.end());
    }
  }
  static void TearDownTestSuite() { delete runs_; }
  static std::map<std::string, RunResult>* runs_;
};
std::map<std::string, RunResult>* PaperSim::runs_ = nullptr;

TEST_F(PaperSim, EveryRunCompletes) {
  for (const auto& [name, r] : *runs_) {
    EXPECT_EQ(r.outcome, Outcome::kCompleted) << name;
    // The suite's runs are results: every one settles, the sine surface's included, whose
    // error follows the surface beyond the settling band.
    EXPECT_EQ(r.metrics["stability"]["verdict"], "settled") << name;
  }
  EXPECT_EQ(runs_->size(), 18u);  // five controllers of the paper and PI on 3 surfaces
}

// 36 claims: 3 (claim 1) + 12 (2) + 4 (3) + 5 (4) + 12 (5), none expected to fail.
TEST_F(PaperSim, ClaimsFileHolds) {
  const auto rows =
      test::ExpectClaimsHold("scenarios/paper-sim/claims.json", test::ToRunSet(*runs_));
  EXPECT_EQ(rows.size(), 36u);
  for (const auto& r : rows) EXPECT_EQ(r.verdict, gate::Verdict::kPass) << r.id;
}

}  // namespace
}  // namespace fb
