// The paper's experiment claims (SPEC §10, paper §V) on the suite scenarios/paper-exp/: the arm
// on the steel tape, clamped / elastic / moving elastic, f_d = 3 N, preset paper-exp, stated as
// data in scenarios/paper-exp/claims.json. The suite is simulated once (ctest runs this binary
// as one test), with the tracking stage shortened from 20-50 s to 20-35 s (half the travel, 1.5
// cycles of the moving stage) to keep ctest's time modest; the contact stage is the suite's,
// 0-20 s. The CI gate (scripts/gate.sh) checks the same claims file on the full 50 s runs.
//
// The claims the suite does not reproduce with the paper-exp presets are marked expected-to-fail
// in the file, with the reason; the table prints them as xfail, and the test asserts that they
// still fail, so a change that makes one hold is noticed and the mark removed.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "plant/mujoco/mujoco_guard.h"
#include "support/suite.h"

namespace fb {
namespace {

TEST(PaperExp, SuiteReproducesTheExperimentClaims) {
  const auto t0 = std::chrono::steady_clock::now();
  std::map<std::string, RunResult> runs;
  for (const char* f : {"clamped", "elastic", "moving_elastic"}) {
    auto r = test::RunAll(
        test::Load(std::string("scenarios/paper-exp/") + f + ".json", {"/task/duration_s=35"}));
    runs.insert(r.begin(), r.end());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("18 runs of 35 s in %.1f s wall\n", wall);
  ASSERT_EQ(runs.size(), 18u);  // the paper's five controllers and PI on 3 supports
  for (const auto& [name, r] : runs) {
    EXPECT_EQ(r.outcome, Outcome::kCompleted) << name;
    EXPECT_EQ(test::MujocoWarningCount(r), 0) << name;
    EXPECT_EQ(r.metrics["stability"]["verdict"], "settled") << name;
  }

  // 48 claims, 10 of them expected to fail: exp near HI on the elastic supports (2), exp
  // overshooting no more than recip (3), recip tracking better than HI on the moving support
  // (1), recip's σ near σ_max while tracking there (1), exp's approach σ below recip's (3).
  const auto rows = test::ExpectClaimsHold("scenarios/paper-exp/claims.json", test::ToRunSet(runs));
  EXPECT_EQ(rows.size(), 48u);
  int xfail = 0;
  for (const auto& r : rows) xfail += r.verdict == gate::Verdict::kExpectedFail;
  EXPECT_EQ(xfail, 10);
}

}  // namespace
}  // namespace fb
