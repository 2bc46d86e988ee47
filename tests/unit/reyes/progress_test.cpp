// The progress reporter behind render --progress (reyes/progress.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reyes/progress.h"

namespace {

TEST(Progress, LineShowsBarCountsAndEstimate) {
  reyes::ProgressState s;
  s.done = 1;
  s.total = 4;
  s.elapsed = 2.0;
  s.remaining = 6.0;
  // 80 columns leave the bar its 40 cells; a quarter of them filled.
  std::string quarter = "[";
  quarter += std::string(10, '#');
  quarter += std::string(30, '-');
  quarter += "]  25%  1/4 buckets  2.0 s, ~6.0 s left";
  EXPECT_EQ(reyes::progress_line(s, 80), quarter);
  s.done = 4;
  s.remaining = 0;
  s.final = true;
  std::string full = "[";
  full += std::string(40, '#');
  full += "] 100%  4/4 buckets  2.0 s";
  EXPECT_EQ(reyes::progress_line(s, 80), full);
}

TEST(Progress, LineFitsNarrowTerminals) {
  reyes::ProgressState s;
  s.done = 50;
  s.total = 100;
  s.elapsed = 1;
  s.remaining = 1;
  EXPECT_LE(reyes::progress_line(s, 30).size(), 30u);
  EXPECT_EQ(reyes::progress_line(s, 30).substr(0, 12), "[#####-----]");  // 10 cells at least
}

TEST(Progress, ReportsStartAndOneFinalState) {
  std::vector<reyes::ProgressState> seen;
  {
    // An interval of an hour: only the first report and the final one come through.
    reyes::Progress p([&](const reyes::ProgressState& s) { seen.push_back(s); }, 3, 3600);
    p.bucket_done();
    p.bucket_done();
    p.bucket_done();
    p.finish();  // already final: nothing more
  }
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].done, 0);
  EXPECT_FALSE(seen[0].final);
  EXPECT_LT(seen[0].remaining, 0);  // unknown before the first bucket
  EXPECT_EQ(seen[1].done, 3);
  EXPECT_EQ(seen[1].total, 3);
  EXPECT_TRUE(seen[1].final);
}

TEST(Progress, FinishReportsAFrameWithoutBuckets) {
  int finals = 0;
  reyes::Progress p([&](const reyes::ProgressState& s) { finals += s.final ? 1 : 0; }, 0);
  p.finish();
  EXPECT_EQ(finals, 1);
}

}  // namespace
