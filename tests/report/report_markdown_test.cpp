// Table 2 and the pairwise tests as report.md shows them: the robust rows, a table per metric, the
// paired rows.
#include "report/report_markdown.hpp"
#include "report/gnuplot.hpp"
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
  EXPECT_NE(pmd.find("| canonical | gt | Mann–Whitney, exact | 4 | 3 | U A = 0.0, U B = 12.0 | — | "
                     "0.05714 | 0.05714 | 0.00 | -38.0 (too few runs for 95%",
                     rob),
            std::string::npos)
      << pmd;
}

// A paired row says so and names the zero differences dropped; an interval shows its achieved
// confidence, "approx." when it comes from the normal approximation.
TEST(PairwiseMarkdown, PairedRowsAndIntervals) {
  // Filled in place (GCC 12 warns of a false maybe-uninitialized when a PairTest is copied).
  std::vector<PairTest> tests(1);
  PairTest& t = tests[0];
  t.a = "seeding";
  t.b = "gt";
  t.n_a = t.n_b = 12;
  t.test = PairTestKind::WilcoxonSignedRank;
  const std::vector<double> x = {1, 2, 2, 3, 0, 0, -1, 4, 5, -2, 3, 6}, y(12, 0.0);
  t.wilcoxon = wilcoxon_signed_rank(x, y);
  t.p_value = t.wilcoxon->p_value;
  t.p_holm = 0.5;
  t.a12 = vargha_delaney_a12(x, y);
  t.shift = hodges_lehmann_paired(x, y, kShiftConfidence);
  ASSERT_TRUE(t.shift.interval.has_value());
  const std::string md = pairwise_markdown(tests);
  EXPECT_NE(
      md.find("| seeding | gt | signed-rank, normal approx., ties | 12 | 12 | W+ = 49.5, W− = "
              "5.5, 2 zeros dropped | 2.200 | 0.0278 | 0.5 | 0.75 | " +
              fmt("%.1f", t.shift.estimate) + " [" + fmt("%.1f", t.shift.interval->lower) + ", " +
              fmt("%.1f", t.shift.interval->upper) + "] (" +
              fmt("%.1f", 100.0 * t.shift.interval->achieved_level) + "%, approx.) |"),
      std::string::npos)
      << md;
}

}  // namespace
}  // namespace snakebot::report
