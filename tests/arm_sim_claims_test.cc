// The paper's simulation claims 1-5 on the arm suite scenarios/arm-sim/,
// with the slider suite's bounds, and the arm's numbers against the slider's, stated as data in
// scenarios/arm-sim/claims.json. Both suites are simulated once (ctest runs this binary as one
// test).
#include <gtest/gtest.h>

#include "plant/mujoco/mujoco_guard.h"
#include "support/suite.h"

namespace fb {
namespace {

class ArmSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runs_ = new std::map<std::string, RunResult>();
    for (const char* suite : {"arm-sim", "paper-sim"})
      for (const char* s : {"plane", "slope", "sine"}) {
        auto r = test::RunAll(test::Load(std::string("scenarios/") + suite + "/" + s + ".json"));
        runs_->insert(r.begin(), r.end());
      }
    warnings_ = new std::vector<std::string>(TakeMujocoWarnings());
  }
  static void TearDownTestSuite() {
    delete runs_;
    delete warnings_;
  }
  static std::map<std::string, RunResult>* runs_;
  static std::vector<std::string>* warnings_;
};
std::map<std::string, RunResult>* ArmSim::runs_ = nullptr;
std::vector<std::string>* ArmSim::warnings_ = nullptr;

TEST_F(ArmSim, EveryRunCompletesWithoutMujocoWarnings) {
  for (const auto& [name, r] : *runs_) {
    EXPECT_EQ(r.outcome, Outcome::kCompleted) << name;
    EXPECT_EQ(test::MujocoWarningCount(r), 0) << name;
    EXPECT_EQ(r.metrics["stability"]["verdict"], "settled") << name;
  }
  EXPECT_EQ(runs_->size(), 36u);
  EXPECT_TRUE(warnings_->empty());
}

// 72 claims: the slider suite's 36 on the arm, and per run (18, PI's included) the arm's overshoot
// within 2 points + 10 % and its tracking RMSE within 15 % + 0.005 N of the slider's.
TEST_F(ArmSim, ClaimsFileHolds) {
  const auto rows = test::ExpectClaimsHold("scenarios/arm-sim/claims.json", test::ToRunSet(*runs_));
  EXPECT_EQ(rows.size(), 72u);
  for (const auto& r : rows) EXPECT_EQ(r.verdict, gate::Verdict::kPass) << r.id;
}

}  // namespace
}  // namespace fb
