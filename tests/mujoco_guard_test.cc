// MuJoCo 2.2.2's handlers: errors come back as values, divergence warnings are counted, bad
// models are clear input errors (STYLE.md, MuJoCo facts).
#include "plant/mujoco_guard.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"

namespace fb {
namespace {

const char* const kBall = R"(<mujoco><worldbody><body><freejoint/>
  <geom type="sphere" size="0.1" mass="1"/></body></worldbody></mujoco>)";

TEST(MujocoGuard, BadStateIsCountedAsDivergence) {
  mjModel* m = LoadModelFromString(kBall, "ball.xml");
  mjData* d = mj_makeData(m);
  TakeMujocoWarnings();
  std::string err;
  ASSERT_TRUE(GuardedStep(m, d, &err)) << err;
  EXPECT_EQ(DivergenceWarningCount(d), 0);
  d->qvel[0] = NAN;
  ASSERT_TRUE(GuardedStep(m, d, &err));  // MuJoCo warns and resets instead of failing
  EXPECT_GE(DivergenceWarningCount(d), 1);
  EXPECT_EQ(FirstDivergenceWarning(d), "mjWARN_BADQVEL");
  const auto warnings = TakeMujocoWarnings();
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("QVEL"), std::string::npos) << warnings[0];
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(MujocoGuard, ErrorInsideAStepReturnsInsteadOfExiting) {
  // A data stack far too small for the step: MuJoCo raises mju_error from mj_stackAlloc.
  mjModel* m = LoadModelFromString(kBall, "ball.xml");
  m->nstack = 10;
  mjData* d = mj_makeData(m);
  std::string err;
  EXPECT_FALSE(GuardedStep(m, d, &err));
  EXPECT_NE(err.find("Stack overflow"), std::string::npos) << err;
  // The process is still fine: the same call works on a sane model.
  mjModel* ok = LoadModelFromString(kBall, "ball.xml");
  mjData* d2 = mj_makeData(ok);
  EXPECT_TRUE(GuardedStep(ok, d2, &err));
  mj_deleteData(d2);
  mj_deleteModel(ok);
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(MujocoGuard, BadModelIsAnInputErrorWithMujocosMessage) {
  try {
    LoadModelFromString("<mujoco><worldbody><geom type='nonsense'/></worldbody></mujoco>",
                        "bad.xml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.xml: MuJoCo rejected the model"), std::string::npos) << what;
    EXPECT_NE(what.find("nonsense"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace fb
