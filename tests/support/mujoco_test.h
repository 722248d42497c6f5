// The MuJoCo warning fixture, in the style of MuJoCo's own MujocoTest (test/fixture.cc): a test
// fails on any MuJoCo warning it did not expect. Warnings of a run are its own
// (RunResult::mujoco_warnings, checked per run by ExpectNoWarnings and test::RunAll); what a
// test provokes by driving a plant or MuJoCo directly is checked when the test ends.
#pragma once

#include <gtest/gtest.h>

#include "runner/run.h"

namespace fb::test {

class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
};

// Fails the current test, naming the run, for each MuJoCo warning of r.
void ExpectNoWarnings(const RunResult& r);

}  // namespace fb::test
