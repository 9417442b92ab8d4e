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
  EXPECT_NE(table2_csv(table2(ex, {})).find(",0,0,,,,,"), std::string::npos);
  const std::string mw = pairwise_csv(tests);
  EXPECT_EQ(mw.substr(0, mw.find('\n')),
            "metric,approach_a,approach_b,test,n_a,n_b,u_a,u_b,w_plus,w_minus,zero_differences,z,"
            "p_two_sided,method,ties,p_holm,a12,shift,shift_lower,shift_upper,shift_confidence,"
            "shift_achieved_confidence,shift_method");
  // Mann–Whitney rows leave the signed-rank cells empty; 4 against 3 runs have no 95% interval.
  EXPECT_NE(mw.find("\nbest_of_run,canonical,gt,mann_whitney,4,3,1,11,,,,0,0.11428571428571428,"
                    "exact,0,0.11428571428571428,0.083333333333333329,-57.5,,,0.94999999999999996,,"
                    "exact\n"),
            std::string::npos)
      << mw;
  EXPECT_NE(mw.find("\nrobust,canonical,gt,mann_whitney,4,3,0,12,,,,0,0.057142857142857"),
            std::string::npos)
      << mw;
}

// A paired row: its W+, W− and zeros, no U; the interval's bounds and achieved confidence.
TEST(PairwiseCsv, PairedRowWithAnInterval) {
  // Filled in place (GCC 12 warns of a false maybe-uninitialized when a PairTest is copied).
  std::vector<PairTest> tests(1);
  PairTest& t = tests[0];
  t.a = "seeding";
  t.b = "gt";
  t.n_a = t.n_b = 9;
  t.test = PairTestKind::WilcoxonSignedRank;
  // Hollander & Wolfe's Example 3.1 (tests/report/paired_stats_test.cpp, effect_size_test.cpp).
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  t.wilcoxon = wilcoxon_signed_rank(x, y);
  t.p_value = t.wilcoxon->p_value;
  t.p_holm = 0.078125;
  t.a12 = 0.5;
  t.shift = hodges_lehmann_paired(x, y, 0.95);
  const std::string csv = pairwise_csv(tests);
  EXPECT_NE(csv.find("\nbest_of_run,seeding,gt,wilcoxon_signed_rank,9,9,,,40,5,0,0,0.0390625,exact,"
                     "0,0.078125,0.5,0.46"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",0.94999999999999996,0.9609375,exact\n"), std::string::npos) << csv;
}

}  // namespace
}  // namespace snakebot::report
