// Replays tests/fuzz/corpus/ (the minimised libFuzzer corpus, every crash it found included)
// through the fuzz entry function: no input may end in anything but a one-line InputError.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz/scenario_fuzz.h"
#include "support/test_support.h"

namespace fb {
namespace {

std::vector<std::string> CorpusFiles() {
  std::vector<std::string> files;
  for (const auto& e :
       std::filesystem::directory_iterator(test::SourceDir() + "/tests/fuzz/corpus"))
    if (e.is_regular_file()) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzCorpus, EveryInputEndsCleanly) {
  const std::vector<std::string> files = CorpusFiles();
  ASSERT_GE(files.size(), 50u) << "the corpus is missing";
  for (const std::string& f : files) {
    const std::string data = test::ReadFile(f);
    try {
      fuzz::FuzzScenarioInput(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
}

TEST(FuzzCorpus, InputSplitsIntoScenarioAndSets) {
  const std::string text = "{\"a\": 1}\n--set /x=1\n--set /y=a\nb";
  const fuzz::FuzzInput in =
      fuzz::SplitFuzzInput(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  EXPECT_EQ(in.scenario, "{\"a\": 1}");
  ASSERT_EQ(in.sets.size(), 2u);
  EXPECT_EQ(in.sets[0], "/x=1");
  EXPECT_EQ(in.sets[1], "/y=a\nb");
  EXPECT_EQ(fuzz::JoinFuzzInput(in), text);
}

}  // namespace
}  // namespace fb
