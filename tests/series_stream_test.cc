// timeseries.csv streamed through a bounded buffer: the same bytes as the series'
// whole CSV text, a run's file equal to its series, and a write that fails half-way leaves no
// file under the finished name (and no temporary one).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "record/result_folder.h"
#include "record/series.h"
#include "runner/run.h"
#include "runner/schema.h"
#include "scenario/scenario.h"
#include "support/mujoco_test.h"
#include "support/test_support.h"

namespace fb {
namespace {

namespace fs = std::filesystem;

class SeriesStreamTest : public test::MujocoTest {};

// 5000 rows of values that exercise %.10g: signs, exponents, NaN, infinities, integers.
Series Awkward() {
  Series s({"t_s", "a", "b", "c"}, 5000);
  for (int i = 0; i < 5000; ++i) {
    const double v[4] = {i * 0.004, std::sin(i) * std::pow(10.0, i % 40 - 20),
                         i % 7 == 0    ? std::numeric_limits<double>::quiet_NaN()
                         : i % 11 == 0 ? -std::numeric_limits<double>::infinity()
                                       : static_cast<double>(i),
                         -1.0 / (i + 1)};
    s.AddRow(v);
  }
  return s;
}

TEST(SeriesStream, PiecesMakeTheSameBytesAsTheWholeText) {
  const Series s = Awkward();
  const std::string whole = s.ToCsv();
  ASSERT_GT(whole.size(), 100000u);
  for (std::size_t buffer :
       {std::size_t{1}, std::size_t{100}, std::size_t{4096}, Series::kCsvBufferBytes}) {
    std::string joined;
    std::size_t pieces = 0, largest = 0;
    s.WriteCsv(
        [&](const char* d, std::size_t n) {
          joined.append(d, n);
          ++pieces;
          largest = std::max(largest, n);
        },
        buffer);
    EXPECT_EQ(joined, whole) << "buffer " << buffer;
    // Bounded: a piece is at most the buffer and one row (a row here is under 100 bytes).
    EXPECT_LE(largest, buffer + 100) << "buffer " << buffer;
    if (buffer < whole.size()) {
      EXPECT_GT(pieces, 1u) << "buffer " << buffer;
    }
  }
}

TEST(SeriesStream, AFailedWriteLeavesNoFileUnderTheName) {
  const std::string dir = test::TempDir("stream-fail");
  const std::string path = dir + "/timeseries.csv";
  const Series s = Awkward();
  int pieces = 0;
  EXPECT_THROW(WriteFileAtomicStreamed(path,
                                       [&](const ByteSink& sink) {
                                         s.WriteCsv(
                                             [&](const char* d, std::size_t n) {
                                               sink(d, n);
                                               if (++pieces == 3)
                                                 throw std::runtime_error("interrupted");
                                             },
                                             4096);
                                       }),
               std::runtime_error);
  EXPECT_EQ(pieces, 3);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::is_empty(dir)) << "a temporary file was left behind";
  // An earlier complete file stays as it was.
  WriteFileAtomic(path, "old\n");
  EXPECT_THROW(WriteFileAtomicStreamed(path,
                                       [](const ByteSink& sink) {
                                         sink("new", 3);
                                         throw std::runtime_error("interrupted");
                                       }),
               std::runtime_error);
  EXPECT_EQ(test::ReadFile(path), "old\n");
  fs::remove_all(dir);
}

TEST_F(SeriesStreamTest, ARunsFileIsItsSeries) {
  const std::vector<Override> sets = {ParseOverride("/task/duration_s=1"),
                                      ParseOverride("/task/tracking_start_s=0.5")};
  const Scenario s =
      LoadScenarioFile(test::SourceDir() + "/scenarios/paper-sim/plane.json", sets, {"*-hi"}).at(0);
  const std::string dir = test::TempDir("stream-run");
  RunOptions opt;
  opt.out_dir = dir;
  opt.key_frames = false;
  const RunResult r = RunScenario(s, opt);
  ASSERT_EQ(r.series.rows(), 250u);
  EXPECT_EQ(test::ReadFile(dir + "/" + s.name + "/timeseries.csv"), r.series.ToCsv());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fb
