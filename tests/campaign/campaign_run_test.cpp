// The campaign library itself (no command line): runs are records of the evaluation layer in run
// order, the rows file writes and reads them back bit for bit, a row that is not this campaign's is
// refused, and a resume from any row gives the rows of one uninterrupted run.

#include "auv/campaign/campaign_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "auv/campaign/campaign_job.hpp"
#include "auv/campaign/summary.hpp"
#include "auv/io/hash.hpp"

namespace auv::campaign {
namespace {

const Campaign& Small() {
  static const Campaign c = LoadCampaign(std::string(AUV_TEST_DATA) + "/campaign/small.json");
  return c;
}

std::vector<Row> AllRows(const Campaign& c, long first = 0, int jobs = 2) {
  std::vector<Row> rows;
  RunOptions o;
  o.jobs = jobs;
  EXPECT_TRUE(RunCampaign(c, first, o, [&](const Row& r) { rows.push_back(r); }));
  return rows;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(CampaignRunTest, RowsComeInRunOrderAndEqualTheirRunAlone) {
  const Campaign& c = Small();
  ASSERT_EQ(c.runs(), 30);
  const std::vector<Row> rows = AllRows(c);
  ASSERT_EQ(rows.size(), 30u);
  for (long i = 0; i < c.runs(); ++i) {
    EXPECT_EQ(rows[i].run, i);
    EXPECT_EQ(rows[i].entry, i % 3);
    EXPECT_EQ(rows[i].scenario_index, i / 3);
  }
  for (long i : {0L, 13L, 29L}) {
    const Row alone = RunOne(c, i);
    EXPECT_EQ(alone.outcome, rows[i].outcome);
    for (const MetricInfo& m : MetricTable()) EXPECT_TRUE(SameBits(m.Of(alone.metrics), m.Of(rows[i].metrics)));
  }
}

TEST(CampaignRunTest, TheRowsFileReadsBackBitForBit) {
  const Campaign& c = Small();
  const std::vector<Row> rows = AllRows(c);
  std::string text = RowsPreamble(c);
  for (const Row& r : rows) text += FormatRow(c, r);
  EXPECT_NE(text.find(io::Fnv1aHex(c.text)), std::string::npos);  // the preamble names the campaign's text
  std::size_t valid = 0;
  const std::vector<Row> back = ParseRows(c, text, "rows.csv", &valid);
  EXPECT_EQ(valid, text.size());
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].outcome, rows[i].outcome);
    EXPECT_TRUE(SameBits(back[i].t_end, rows[i].t_end));
    for (const MetricInfo& m : MetricTable()) {
      EXPECT_TRUE(SameBits(m.Of(back[i].metrics), m.Of(rows[i].metrics)) ||
                  (std::isnan(m.Of(back[i].metrics)) && std::isnan(m.Of(rows[i].metrics))))
          << m.name << " of row " << i;
    }
  }
  // the summaries of the rows and of the rows read back are the same
  EXPECT_EQ(Summarize(c, back).entries[1].metrics[0].mean.value, Summarize(c, rows).entries[1].metrics[0].mean.value);
  // a line cut short by a kill is not a row
  const std::string cut = text.substr(0, text.size() - 5);
  EXPECT_EQ(ParseRows(c, cut, "rows.csv", &valid).size(), rows.size() - 1);
  EXPECT_LT(valid, cut.size());
}

TEST(CampaignRunTest, ARowOfAnotherCampaignOrOutOfPlaceIsRefused) {
  const Campaign& c = Small();
  const std::vector<Row> rows = AllRows(c);
  const std::string preamble = RowsPreamble(c);
  std::size_t valid = 0;
  // rows 0 and 2: row 1 is missing
  EXPECT_THROW(ParseRows(c, preamble + FormatRow(c, rows[0]) + FormatRow(c, rows[2]), "rows.csv", &valid), ConfigError);
  // an unknown outcome
  std::string line = FormatRow(c, rows[0]);
  line.replace(line.find("completed"), 9, "finished!");
  EXPECT_THROW(ParseRows(c, preamble + line, "rows.csv", &valid), ConfigError);
  // another campaign's text
  Campaign other = c;
  other.text += " ";
  EXPECT_THROW(ParseRows(other, preamble + FormatRow(c, rows[0]), "rows.csv", &valid), ConfigError);
}

TEST(CampaignRunTest, AResumeFromAnyRowGivesTheRowsOfOneRun) {
  const Campaign& c = Small();
  const std::vector<Row> all = AllRows(c, 0, 1);
  for (long first : {1L, 17L, 29L}) {
    const std::vector<Row> rest = AllRows(c, first, 2);
    ASSERT_EQ(rest.size(), static_cast<std::size_t>(c.runs() - first));
    for (std::size_t i = 0; i < rest.size(); ++i) {
      EXPECT_EQ(FormatRow(c, rest[i]), FormatRow(c, all[static_cast<std::size_t>(first) + i]));
    }
  }
}

TEST(CampaignRunTest, TheBeforeRunHookCanFailARunAndTheErrorReachesTheCaller) {
  const Campaign& c = Small();
  RunOptions o;
  o.jobs = 2;
  o.before_run = [](long run) {
    if (run == 5) throw std::runtime_error("run 5 failed");
  };
  long delivered = 0;
  EXPECT_THROW(RunCampaign(c, 0, o, [&](const Row&) { ++delivered; }), std::runtime_error);
  EXPECT_LE(delivered, 5);  // no row at or after the failed one is handed on in order
}

}  // namespace
}  // namespace auv::campaign
