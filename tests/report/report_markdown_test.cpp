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

// The paper's question as report.md shows it: a row per step with the shift of the higher arm
// over the lower (here tested the other way round), the verdict per metric, or why it is unread.
TEST(PaperQuestionMarkdown, StepsVerdictsAndTheRule) {
  std::vector<PairTest> tests(2);
  for (PairTest& t : tests) {
    t.n_a = t.n_b = 30;
    t.test = PairTestKind::WilcoxonSignedRank;
    t.shift.interval = ShiftInterval{0, 0, 0.952, 140};
  }
  tests[0].a = "seeding";
  tests[0].b = "gt";
  tests[0].p_holm = 0.012;
  tests[0].a12 = 0.3;
  tests[0].shift.estimate = -7.5;
  tests[0].shift.interval->lower = -12.25;
  tests[0].shift.interval->upper = -2.0;
  tests[1].a = "seeding";
  tests[1].b = "canonical";
  tests[1].test = PairTestKind::MannWhitney;
  tests[1].n_b = 28;
  tests[1].p_holm = 0.2;
  tests[1].a12 = 0.58;
  tests[1].shift.estimate = 3.0;
  tests[1].shift.interval->lower = -4.0;
  tests[1].shift.interval->upper = 9.0;
  const std::string md = paper_question_section(tests, kPaperOrdering);
  EXPECT_EQ(md.rfind("## The paper's question: gt > seeding > canonical?\n\n", 0), 0u) << md;
  EXPECT_NE(md.find("| best-of-run | gt > seeding | signed-rank | 30 pairs | 7.5 [2.0, 12.2] "
                    "(95.2%) | 0.70 | 0.012 | higher |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| best-of-run | seeding > canonical | Mann–Whitney | 30, 28 | 3.0 [-4.0, "
                    "9.0] (95.2%) | 0.58 | 0.2 | no difference found |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- On the best-of-run: **gt > seeding > canonical not shown**."),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("robust value |"), std::string::npos) << md;
  const std::string unread = paper_question_section(tests, {"gt-literal", "gt"});
  EXPECT_NE(unread.find("## The ordering gt-literal > gt?\n\nNot read:"), std::string::npos)
      << unread;
}

}  // namespace
}  // namespace snakebot::report
