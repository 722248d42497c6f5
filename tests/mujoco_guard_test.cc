// MuJoCo 2.2.2's handlers: errors come back as values, divergence warnings are counted, bad
// models are clear input errors.
#include "plant/mujoco/mujoco_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>

#include "core/errors.h"
#include "plant/mujoco/mjcf_writeback.h"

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

// A text compiled before comes back as a copy of that compile: equal bit for bit, and its own.
TEST(MujocoGuard, ATextCompiledBeforeIsCopiedNotShared) {
  const std::string text = std::string(kBall).replace(std::string(kBall).find("0.1"), 3, "0.125");
  mjModel* a = LoadModelFromString(text, "cached-ball.xml");
  mjModel* b = LoadModelFromString(text, "cached-ball.xml");
  ASSERT_NE(a, b);
  EXPECT_EQ(FirstModelDifference(a, b), "");
  EXPECT_EQ(a->geom_size[0], 0.125);
  a->geom_size[0] = 0.5;  // an edit of one is not seen by the other, nor by the next load
  mjModel* c = LoadModelFromString(text, "cached-ball.xml");
  EXPECT_EQ(b->geom_size[0], 0.125);
  EXPECT_EQ(c->geom_size[0], 0.125);
  // The same text under another name is another model (the name is its file in MuJoCo's VFS).
  mjModel* d = LoadModelFromString(text, "other-ball.xml");
  EXPECT_EQ(FirstModelDifference(b, d), "");
  for (mjModel* m : {a, b, c, d}) mj_deleteModel(m);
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

// Every call that can raise goes through the same guard: errors of set-up calls are exceptions
// with MuJoCo's message.
TEST(MujocoGuard, ErrorsInSetupCallsAreMujocoErrors) {
  mjModel* m = LoadModelFromString(kBall, "ball.xml");
  m->nstack = 10;  // too small for mj_setConst's scratch space
  mjData* d = MakeData(m, "ball.xml");
  try {
    SetConst(m, d, "ball.xml");
    FAIL() << "expected a MujocoError";
  } catch (const MujocoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ball.xml: mj_setConst: MuJoCo error: "), std::string::npos) << what;
    EXPECT_NE(what.find("Stack overflow"), std::string::npos) << what;
  }
  mj_deleteData(d);
  m->nstack = -1000000;  // an allocation MuJoCo cannot make
  try {
    MakeData(m, "ball.xml");
    FAIL() << "expected a MujocoError";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("ball.xml: mj_makeData: MuJoCo error: Could not allocate"),
              std::string::npos)
        << e.what();
  }
  mj_deleteModel(m);
}

// The handlers are installed once and stay: nothing swaps them, guarded calls nest, and an
// error on one thread comes back on that thread while another keeps stepping.
TEST(MujocoGuard, ErrorsComeBackOnTheThreadThatRaisedThem) {
  InstallMujocoHandlers();
  void (*const error_handler)(const char*) = mju_user_error;
  void (*const warning_handler)(const char*) = mju_user_warning;
  ASSERT_NE(error_handler, nullptr);
  std::string inner_error;
  bool inner_ok = true;
  const bool outer_ok = TryMujoco(
      [&inner_ok, &inner_error] { inner_ok = TryMujoco([] { mju_error("inner"); }, &inner_error); },
      nullptr);
  EXPECT_TRUE(outer_ok);
  EXPECT_FALSE(inner_ok);
  EXPECT_EQ(inner_error, "inner");

  std::string thread_error;
  std::thread failing([&thread_error] {
    mjModel* m = LoadModelFromString(kBall, "ball.xml");
    m->nstack = 10;
    mjData* d = MakeData(m, "ball.xml");
    for (int i = 0; i < 200 && thread_error.empty(); ++i) GuardedStep(m, d, &thread_error);
    mj_deleteData(d);
    mj_deleteModel(m);
  });
  mjModel* m = LoadModelFromString(kBall, "ball.xml");
  mjData* d = MakeData(m, "ball.xml");
  std::string err;
  bool all_ok = true;
  for (int i = 0; i < 2000; ++i) all_ok = GuardedStep(m, d, &err) && all_ok;
  failing.join();
  EXPECT_TRUE(all_ok) << err;
  EXPECT_NE(thread_error.find("Stack overflow"), std::string::npos) << thread_error;
  EXPECT_EQ(mju_user_error, error_handler);
  EXPECT_EQ(mju_user_warning, warning_handler);
  mj_deleteData(d);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace fb
