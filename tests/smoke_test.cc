#include <gtest/gtest.h>

#include "support/test_support.h"

TEST(Smoke, ListPrintsControllers) {
  const auto r = fb::test::RunCli("list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("dahi"), std::string::npos);
}
