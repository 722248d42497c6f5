#include "support/mujoco_test.h"

#include "plant/mujoco/mujoco_guard.h"

namespace fb::test {

void MujocoTest::SetUp() {
  InstallMujocoHandlers();
  TakeMujocoWarnings();  // what an earlier test left on this thread is not this test's
}

void MujocoTest::TearDown() {
  for (const std::string& w : TakeMujocoWarnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
}

void ExpectNoWarnings(const RunResult& r) {
  for (const std::string& w : r.mujoco_warnings)
    ADD_FAILURE() << "run " << r.name << ": MuJoCo warning: " << w;
}

}  // namespace fb::test
