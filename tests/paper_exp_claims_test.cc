// The paper's experiment claims (paper §V) on the suite scenarios/paper-exp/: the arm
// on the steel tape, clamped / elastic / moving elastic, f_d = 3 N, preset paper-exp, stated as
// data in scenarios/paper-exp/claims.json.
//
// Under ctest the runs are the gate's (scripts/gate.sh simulates the three suites at full length
// into build/gate/results/ first: the ctest fixture suite_results), read back from their
// metrics.json through FORCEBENCH_SUITE_RESULTS, so the 18 tape runs are simulated once per
// ctest, not twice. Run on its own (build/tests/paper_exp_claims_test) it simulates the suite
// itself, with the tracking stage shortened from 20-50 s to 20-35 s (half the travel, 1.5 cycles
// of the moving stage); the contact stage is the suite's, 0-20 s.
//
// The claims the suite does not reproduce with the paper-exp presets are marked expected-to-fail
// in the file, with the reason; the table prints them as xfail, and the test asserts that they
// still fail, so a change that makes one hold is noticed and the mark removed.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "gate/results.h"
#include "scenario/json_strict.h"
#include "support/suite.h"

namespace fb {
namespace {

// The suite's 18 runs: from the gate's results when FORCEBENCH_SUITE_RESULTS names them,
// simulated here otherwise.
gate::RunSet SuiteRuns() {
  if (const char* dir = std::getenv("FORCEBENCH_SUITE_RESULTS")) {
    std::printf("the runs of %s (written by the gate)\n", dir);
    gate::RunSet all = gate::LoadResults({dir}, LoadStrictJsonFile);
    gate::RunSet exp;
    for (auto& [name, doc] : all)
      if (name.rfind("exp-", 0) == 0) exp.emplace(name, std::move(doc));
    return exp;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::map<std::string, RunResult> runs;
  for (const char* f : {"clamped", "elastic", "moving_elastic"}) {
    auto r = test::RunAll(
        test::Load(std::string("scenarios/paper-exp/") + f + ".json", {"/task/duration_s=35"}));
    runs.insert(r.begin(), r.end());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("18 runs of 35 s in %.1f s wall\n", wall);
  return test::ToRunSet(runs);
}

nlohmann::json::json_pointer Ptr(const char* p) { return nlohmann::json::json_pointer(p); }

TEST(PaperExp, SuiteReproducesTheExperimentClaims) {
  const gate::RunSet runs = SuiteRuns();
  ASSERT_EQ(runs.size(), 18u);  // the paper's five controllers and PI on 3 supports
  for (const auto& [name, m] : runs) {
    EXPECT_EQ(m.at(Ptr("/outcome/status")), "completed") << name;
    EXPECT_EQ(m.at(Ptr("/mujoco_warnings/count")), 0) << name;
    EXPECT_EQ(m.at(Ptr("/stability/verdict")), "settled") << name;
  }

  // 48 claims, 10 of them expected to fail: exp near HI on the elastic supports (2), exp
  // overshooting no more than recip (3), recip tracking better than HI on the moving support
  // (1), recip's σ near σ_max while tracking there (1), exp's approach σ below recip's (3).
  const auto rows = test::ExpectClaimsHold("scenarios/paper-exp/claims.json", runs);
  EXPECT_EQ(rows.size(), 48u);
  int xfail = 0;
  for (const auto& r : rows) xfail += r.verdict == gate::Verdict::kExpectedFail;
  EXPECT_EQ(xfail, 10);
}

}  // namespace
}  // namespace fb
