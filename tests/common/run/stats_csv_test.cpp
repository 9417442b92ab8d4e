// stats.csv: every row written and read back equal, the committed results of older snakebots
// still read, and bad input named by line and column.
#include "common/run/stats_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;
using testing::input_error_of;

std::vector<StatsRow> some_rows() {
  return {StatsRow{Stage::Locomotion, 0, 50, 50, 23.210326320074568, 2.1793861086579605, 0,
                   4.683669779388207, 9.03, Terrain::Smooth, 4.666, Incidents{0, 0, 0, 0},
                   GenerationFigures{50, 50, 0, 48, 3.79}},
          StatsRow{Stage::Sensing, 7, 400, 390, 0.1 + 0.2, 1.0 / 3.0, 2, 3, 4, Terrain::Rough, 1e6,
                   Incidents{1, 2, 3, UINT64_MAX},
                   GenerationFigures{50, 40, 1.0 / 7.0, UINT64_MAX, 0.1 + 0.7}},
          // A row of a snakebot before the figures, resumed by this one.
          StatsRow{Stage::Sensing, 9, 500, 490, 120, 60, 50, 10, 30, Terrain::Rough, 13.5,
                   Incidents{0, 1, 0, 0}},
          // A row of an older snakebot: no incidents, no figures.
          StatsRow{Stage::Sensing, 8, 450, 440, 120, 60, 50, 10, 30, Terrain::Rough, 12.5,
                   std::nullopt}};
}

TEST(StatsCsv, RoundTripsEveryRow) {
  const std::vector<StatsRow> rows = some_rows();
  const std::string text = format_stats_csv(rows);
  EXPECT_EQ(text.substr(0, text.find('\n')), kStatsHeader);
  EXPECT_EQ(parse_stats_csv(text, "stats.csv"), rows) << text;
  EXPECT_THAT(text, HasSubstr("\n2,7,400,390,0.30000000000000004,0.3333333333333333,2,3,4,1,"
                              "1e+06,1,2,3,18446744073709551615,50,40,0.14285714285714285,"
                              "18446744073709551615,0.7999999999999999\n"));
  EXPECT_THAT(text, HasSubstr("\n2,8,450,440,120,60,50,10,30,1,12.5,,,,,,,,,\n"));
  EXPECT_THAT(text, HasSubstr("\n2,9,500,490,120,60,50,10,30,1,13.5,0,1,0,0,,,,,\n"));
  // Rows without the header (a checkpoint's copy), of any of the three column counts.
  std::string lines;
  for (const StatsRow& r : rows)
    lines += format_stats_row(r);
  EXPECT_EQ(parse_stats_rows(lines, "cp"), rows);
  EXPECT_EQ(parse_stats_rows("2,8,450,440,120,60,50,10,30,1,12.5\n", "cp"),
            std::vector<StatsRow>{rows[3]});
  EXPECT_EQ(parse_stats_rows("2,9,500,490,120,60,50,10,30,1,13.5,0,1,0,0\n", "cp"),
            std::vector<StatsRow>{rows[2]});
  EXPECT_TRUE(parse_stats_rows("", "cp").empty());
}

// A stats.csv of the snakebot before the figures (header and rows of 15 columns) is still read.
TEST(StatsCsv, ReadsTheHeaderBeforeTheFigures) {
  const std::vector<StatsRow> rows = parse_stats_csv(
      std::string(kStatsHeaderWithoutFigures) + "\n2,9,500,490,120,60,50,10,30,1,13.5,0,1,0,0\n",
      "stats.csv");
  EXPECT_EQ(rows, std::vector<StatsRow>{some_rows()[2]});
}

TEST(StatsCsv, TotalIncidentsNeedEveryRow) {
  std::vector<StatsRow> rows = some_rows();
  EXPECT_EQ(total_incidents(rows), std::nullopt);
  rows.pop_back();
  EXPECT_EQ(total_incidents(rows), (Incidents{1, 3, 3, UINT64_MAX}));
  EXPECT_EQ(total_incidents({}), Incidents{});
}

// The committed results have the headers of older snakebots: without the incident columns, or
// without the generation's figures.
TEST(StatsCsv, ReadsTheCommittedResults) {
  const std::string root = SNAKEBOT_SOURCE_DIR;
  const std::vector<StatsRow> mid = read_stats(root + "/results/mid/gt/run-00");
  ASSERT_EQ(mid.size(), 40u);
  EXPECT_EQ(mid[0], (StatsRow{Stage::Locomotion, 0, 50, 50, 23.210326320074568, 2.1793861086579605,
                              0, 4.683669779388207, 9.03, Terrain::Smooth, 4.666, std::nullopt}));
  const std::vector<StatsRow> laptop = read_stats(root + "/results/laptop/n1/gt/run-00");
  ASSERT_EQ(laptop.size(), 20u);
  EXPECT_EQ(laptop[0].mean_tree_size, 9.7833333333333332);
  EXPECT_EQ(laptop.back().stage, Stage::Sensing);
  // Later ones have the incidents, and none has the generation's own figures.
  const std::vector<StatsRow> pool = read_stats(root + "/results/mid-pool-s8/gt/run-00");
  ASSERT_FALSE(pool.empty());
  EXPECT_TRUE(pool[0].incidents.has_value());
  EXPECT_FALSE(pool[0].figures.has_value());
  EXPECT_FALSE(mid[0].figures.has_value());
}

TEST(StatsCsv, BadInputNamesTheLineAndTheColumn) {
  const std::string header = std::string(kStatsHeader) + "\n";
  const auto error = [](const std::string& text) {
    return input_error_of([&] { parse_stats_csv(text, "stats.csv"); });
  };
  EXPECT_THAT(error(""), HasSubstr("stats.csv:1: empty file"));
  EXPECT_THAT(error("stage,generation,best\n2,0,1\n"),
              HasSubstr("stats.csv:1: the header must be"));
  const std::string row = "2,0,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,10,1,9,3.5\n";
  EXPECT_EQ(error(header + row + "2,1,10,10,abc,4,3,2,1,0,0.5,0,0,0,0,10,10,1,9,3.5\n"),
            "stats.csv:3: column \"best\" must be a number, not \"abc\"");
  EXPECT_EQ(error(header + "3,0,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,10,1,9,3.5\n"),
            "stats.csv:2: column \"stage\" must be 1 or 2 (the stage), not \"3\"");
  EXPECT_THAT(error(header + "2,0,10,10,5,4,3,2,1,2,0.5,0,0,0,0,10,10,1,9,3.5\n"),
              HasSubstr("column \"rough\" must be 0 (smooth terrain) or 1 (rough)"));
  EXPECT_THAT(error(header + "2,-1,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,10,1,9,3.5\n"),
              HasSubstr("column \"generation\""));
  EXPECT_THAT(error(header + "2,0,10,10,5,4,3,2,1,0,0.5,1,,,,10,10,1,9,3.5\n"),
              HasSubstr("column \"escaped_trials\" must be a count >= 0 (all four"));
  EXPECT_EQ(error(header + "2,0,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,,1,9,3.5\n"),
            "stats.csv:2: column \"generation_simulations\" must be a count >= 0 (all five cells "
            "empty for a row of an older snakebot), not \"\"");
  EXPECT_EQ(error(header + "2,0,10,10,5,4,3,2,1,0,0.5,0,0,0,0,10,10,x,9,3.5\n"),
            "stats.csv:2: column \"worst\" must be a number, not \"x\"");
  EXPECT_EQ(error(header + "2,0,10\n"), "stats.csv:2: expected 20 columns, found 3");
  EXPECT_EQ(error(std::string(kStatsHeaderWithoutIncidents) + "\n" + row),
            "stats.csv:2: expected 11 columns, found 20");
  EXPECT_EQ(error(std::string(kStatsHeaderWithoutFigures) + "\n" + row),
            "stats.csv:2: expected 15 columns, found 20");
}

TEST(StatsCsv, TimesAreRoundedToTheMillisecond) {
  EXPECT_EQ(round_to_milliseconds(1.23449), 1.234);
  EXPECT_EQ(round_to_milliseconds(257.9725001), 257.973);
}

class StatsCsvFile : public testing::ScratchDirTest {};

TEST_F(StatsCsvFile, IsReadBackAsWritten) {
  write_stats(dir_, some_rows());
  EXPECT_EQ(read_stats(dir_), some_rows());
}

}  // namespace
}  // namespace snakebot
