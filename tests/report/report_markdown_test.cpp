// Table 2 and the Mann–Whitney tests as report.md shows them: the robust rows, a table per metric.
#include "report/report_markdown.hpp"
#include "support/experiment_fixture.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace snakebot::report {
namespace {

class ReportMarkdownTest : public testing::ExperimentFolderTest {};

TEST_F(ReportMarkdownTest, Table2AndTheTestsShowTheRobustValue) {
  const ExperimentFolder ex = read_experiment_folder(dir_);
  const std::vector<RunRobustValue> robust = testing::fixture_robust_values();
  const auto rows = table2(ex, {}, robust);
  const std::vector<PairTest> tests = pairwise_tests(ex, robust);
  const std::string md = table2_markdown(rows, {});
  EXPECT_NE(
      md.find("| Robust value: runs re-run (K unseen trials each) | 4 (K = 10) | 3 (K = 10) |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| Robust value: average ± std. dev. | 12.8 ± 11.6 | 50.0 ± 10.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| Robust value: median | 8.0 | 50.0 |"), std::string::npos) << md;
  EXPECT_EQ(table2_markdown(table2(ex, {}), {}).find("Robust value"), std::string::npos);
  const std::string pmd = pairwise_markdown(tests);
  const std::size_t best = pmd.find("On best-of-run fitness (");
  const std::size_t rob = pmd.find("On the robust value (");
  ASSERT_NE(best, std::string::npos) << pmd;
  ASSERT_NE(rob, std::string::npos) << pmd;
  EXPECT_LT(best, rob);
  EXPECT_NE(pmd.find("| canonical | gt | 4 | 3 | 0.0 | 12.0 | — | 0.05714 | exact |", rob),
            std::string::npos)
      << pmd;
}

}  // namespace
}  // namespace snakebot::report
