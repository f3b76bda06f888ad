// The binary form of the field tables (the one format MPI ranks exchange): a run record travels
// bit for bit, NaN metrics, legs and texts included, and short or corrupt bytes are refused.

#include "auv/io/field_bytes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "auv/config_io.hpp"
#include "auv/eval/run_record.hpp"

namespace auv::eval {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

RunRecord Example() {
  RunRecord r;
  r.run = 123456789012L;
  r.entry = 3;
  r.scenario_index = 41;
  r.scenario = "table2.g7";
  r.duration = 2200;
  r.invalid_gains = true;
  r.outcome = Outcome::kPitchLimit;
  r.message = "pitch |theta| = 81 deg > 80 deg, with a comma, and \"quotes\"\n";
  r.t_end = 1234.56;
  r.steps = 123456;
  double x = 0.1;
  for (const MetricInfo& m : MetricTable()) r.metrics.*m.member = (x *= 1.7);
  r.metrics.e_l = std::nan("");
  r.metrics.settling_time = -std::numeric_limits<double>::infinity();
  r.metrics.samples = 123457;
  LegMetrics leg;
  leg.name = "line 1";
  leg.t0 = 10;
  leg.t1 = 20;
  leg.samples = 1001;
  leg.cross_track_rms = 0.25;
  leg.depth_error_max = std::nan("");
  r.legs = {leg, leg};
  r.legs[1].name = "end";
  r.wall_time_s = 0.75;
  return r;
}

TEST(FieldBytesTest, ARunRecordRoundTripsBitForBit) {
  RunRecord a = Example();
  std::string bytes;
  io::AppendBytes(a, &bytes);
  io::AppendBytes(a, &bytes);  // two, one after the other
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  for (int k = 0; k < 2; ++k) {
    RunRecord b;
    io::ReadBytes(&p, end, &b);
    EXPECT_EQ(b.run, a.run);
    EXPECT_EQ(b.entry, a.entry);
    EXPECT_EQ(b.scenario_index, a.scenario_index);
    EXPECT_EQ(b.scenario, a.scenario);
    EXPECT_EQ(b.invalid_gains, a.invalid_gains);
    EXPECT_EQ(b.outcome, a.outcome);
    EXPECT_EQ(b.message, a.message);
    EXPECT_EQ(b.steps, a.steps);
    EXPECT_TRUE(SameBits(b.t_end, a.t_end));
    EXPECT_TRUE(SameBits(b.duration, a.duration));
    for (const MetricInfo& m : MetricTable()) EXPECT_TRUE(SameBits(m.Of(b.metrics), m.Of(a.metrics))) << m.name;
    EXPECT_EQ(b.metrics.samples, a.metrics.samples);
    ASSERT_EQ(b.legs.size(), 2u);
    EXPECT_EQ(b.legs[1].name, "end");
    EXPECT_EQ(b.legs[0].samples, 1001);
    EXPECT_TRUE(SameBits(b.legs[0].depth_error_max, a.legs[0].depth_error_max));
    EXPECT_TRUE(SameBits(b.wall_time_s, a.wall_time_s));
  }
  EXPECT_EQ(p, end);
}

TEST(FieldBytesTest, ShortOrCorruptBytesAreRefused) {
  RunRecord a = Example();
  std::string bytes;
  io::AppendBytes(a, &bytes);
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, bytes.size() / 2, bytes.size() - 1}) {
    const std::string part = bytes.substr(0, cut);
    const char* p = part.data();
    RunRecord b;
    EXPECT_THROW(io::ReadBytes(&p, p + part.size(), &b), std::runtime_error) << "cut at " << cut;
  }
  // a text length beyond the bytes (the scenario name's length, after run, entry and index)
  std::string corrupt = bytes;
  const std::size_t at = sizeof(double) + 2 * sizeof(std::int32_t);
  const std::uint64_t huge = ~std::uint64_t{0};
  std::memcpy(&corrupt[at], &huge, sizeof huge);
  const char* p = corrupt.data();
  RunRecord b;
  EXPECT_THROW(io::ReadBytes(&p, p + corrupt.size(), &b), std::runtime_error);
}

}  // namespace
}  // namespace auv::eval
