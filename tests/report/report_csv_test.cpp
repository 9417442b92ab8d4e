// The CSV files beside the report's tables: Table 2's robust cells and the tests on both metrics.
#include "report/report_csv.hpp"
#include "support/experiment_fixture.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace snakebot::report {
namespace {

class ReportCsvTest : public testing::ExperimentFolderTest {};

TEST_F(ReportCsvTest, Table2AndTheTestsHoldTheRobustValue) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  const std::vector<RunRobustValue> robust = testing::fixture_robust_values();
  const auto rows = table2(ex, {}, robust);
  const std::vector<PairTest> tests = pairwise_tests(ex, robust);
  const std::string csv = table2_csv(rows);
  EXPECT_NE(csv.find(",robust_runs,robust_trials,robust_average,robust_median,robust_std,"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",4,10,12.75,8,11.6"), std::string::npos) << csv;
  EXPECT_NE(table2_csv(table2(ex, {})).find(",0,0,,,,\n"), std::string::npos);
  const std::string mw = pairwise_csv(tests);
  EXPECT_NE(mw.find("\nbest_of_run,canonical,gt,4,3,1,11,"), std::string::npos) << mw;
  EXPECT_NE(mw.find("\nrobust,canonical,gt,4,3,0,12,0,0.057142857142857"), std::string::npos) << mw;
}

}  // namespace
}  // namespace snakebot::report
