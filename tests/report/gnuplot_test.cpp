// report/gnuplot.cpp: the two-format script every figure is drawn with, the hand-drawn legend,
// rendering (skipped when asked, when gnuplot is missing, and reported when it fails), and the
// small text helpers.
#include "report/gnuplot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "common/base/errors.hpp"
#include "report/shell.hpp"
#include "support/files.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;
using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::StartsWith;

class GnuplotTest : public testing::ScratchDirTest {};

TEST(Gnuplot, FmtFormatsOneNumber) {
  EXPECT_EQ(fmt("%.2f", 3.14159), "3.14");
  EXPECT_EQ(fmt("%g", 1e-7), "1e-07");
  EXPECT_EQ(fmt("x = %.1f m", -0.25), "x = -0.2 m");
}

TEST(Gnuplot, QuotesDoubleTheSingleQuote) {
  EXPECT_EQ(gnuplot_quote(""), "''");
  EXPECT_EQ(gnuplot_quote("plain"), "'plain'");
  EXPECT_EQ(gnuplot_quote("it's 'GT'"), "'it''s ''GT'''");
  EXPECT_EQ(gnuplot_quote("a \"b\" \\n"), "'a \"b\" \\n'");  // nothing else is special
}

TEST_F(GnuplotTest, WriteTextFileReplacesAFileAndFailsOnAnUnwritablePath) {
  const fs::path p = dir_ / "a.gp";
  write_text_file(p, "first, longer text\n");
  write_text_file(p, "second\n");
  EXPECT_EQ(testing::slurp(p), "second\n");
  const fs::path missing = dir_ / "no-such-folder" / "a.gp";
  try {
    write_text_file(missing, "x");
    ADD_FAILURE() << "no error";
  } catch (const RuntimeFailure& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot be written");
  }
}

TEST(Gnuplot, TheVectorFormatIsPdfOrSvgAndStaysSo) {
  const std::string ext = vector_extension();
  EXPECT_TRUE(ext == "pdf" || ext == "svg") << ext;
  EXPECT_EQ(vector_extension(), ext);
}

// The script draws the body once per format from `reset`, with the data blocks before the loop.
TEST(Gnuplot, TheTwoFormatScriptDrawsTheBodyOncePerFormat) {
  const std::string ext = vector_extension();
  const Canvas canvas{7.0, 4.0, 9.0};
  const std::string s =
      two_format_script("fig", canvas, "plot $d with lines", "$d << EOD\n1 2\nEOD\n");
  EXPECT_THAT(s, StartsWith("# Renders fig.png and fig." + ext + ": gnuplot fig.gp"));
  const std::size_t data = s.find("$d << EOD\n1 2\nEOD\n");
  const std::size_t loop = s.find("do for [format in 'png " + ext + "'] {\nreset\n");
  ASSERT_NE(data, std::string::npos) << s;
  ASSERT_NE(loop, std::string::npos) << s;
  EXPECT_LT(data, loop);
  EXPECT_THAT(s, HasSubstr("set output 'fig.'.format\n"));
  // The body gets its line end; the loop closes the output before the next format.
  EXPECT_THAT(s, EndsWith("plot $d with lines\nunset output\n}\n"));
  // 150 pixels per inch in the PNG, text and lines scaled by 150 / 72.
  EXPECT_THAT(s, HasSubstr("size 1050,600"));
  EXPECT_THAT(s, HasSubstr("'Sans,9'"));
  if (ext == "pdf")
    EXPECT_THAT(s, HasSubstr("set terminal pdfcairo enhanced font 'Sans,9' fontscale 1 "
                             "linewidth 2 size 7in,4in"));
  else
    EXPECT_THAT(s, HasSubstr("set terminal svg enhanced font 'Sans,9' size 504,288"));
  // No data blocks: the loop comes right after the heading; a body ending in '\n' keeps one.
  const std::string bare = two_format_script("g", Canvas{}, "plot x\n");
  EXPECT_THAT(bare, HasSubstr(": gnuplot g.gp (in this folder).\ndo for [format"));
  EXPECT_THAT(bare, EndsWith("plot x\nunset output\n}\n"));
}

// Entries fill rows of `per_row` from the top left; each sample in its colour, its text quoted.
TEST(Gnuplot, TheLegendPlacesEveryEntryInItsRowAndColumn) {
  const std::string s = legend_plot({{LegendSample::Box, "", "#112233", "box"},
                                     {LegendSample::Line, "lw 2 dt 2", "#445566", "it's a line"},
                                     {LegendSample::Point, "pt 7 ps 0.5", "#778899", "point"}},
                                    2);
  EXPECT_THAT(s, StartsWith("unset border\nunset tics\n"));
  EXPECT_THAT(s, EndsWith("plot NaN notitle\n"));
  // Two rows (y 0.75 and 0.25), two columns 0.49 wide starting at x 0.02; samples 0.06 long.
  EXPECT_THAT(s, HasSubstr("set object rect from 0.02,0.65 to 0.08,0.85 fc rgb '#112233' fs "
                           "solid noborder\n"));
  EXPECT_THAT(s, HasSubstr("set label 'box' at 0.09,0.75 left noenhanced font ',7'\n"));
  EXPECT_THAT(s, HasSubstr("set arrow from 0.51,0.75 to 0.57,0.75 nohead lw 2 dt 2 lc rgb "
                           "'#445566'\n"));
  EXPECT_THAT(s, HasSubstr("set label 'it''s a line' at 0.58,0.75 left"));
  EXPECT_THAT(s, HasSubstr("set label '' at 0.05,0.25 point pt 7 ps 0.5 lc rgb '#778899'\n"));
  EXPECT_THAT(s, HasSubstr("set label 'point' at 0.09,0.25 left"));
  // Fewer entries than a row holds: one row, in the middle.
  const std::string one = legend_plot({{LegendSample::Line, "lw 1", "#000000", "only"}}, 4);
  EXPECT_THAT(one, HasSubstr("set arrow from 0.02,0.5 to 0.06,0.5 nohead lw 1"));
}

TEST_F(GnuplotTest, ScriptsOnlyRendersNothingAndSaysSo) {
  const fs::path script = dir_ / "fig.gp";
  write_text_file(script, two_format_script("fig", Canvas{}, "plot x"));
  const FigureResult r = render_gnuplot(script, "fig", Rendering::ScriptsOnly);
  EXPECT_FALSE(r.rendered);
  EXPECT_EQ(r.message, "rendering not requested");
  EXPECT_EQ(r.script, script);
  EXPECT_EQ(r.png, dir_ / "fig.png");
  EXPECT_EQ(r.vector, dir_ / ("fig." + vector_extension()));
  EXPECT_FALSE(fs::exists(r.png));
}

// PATH set for the test's length.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& path) {
    if (const char* old = std::getenv("PATH")) old_ = old;
    setenv("PATH", path.c_str(), 1);
  }
  ~ScopedPath() {
    if (old_)
      setenv("PATH", old_->c_str(), 1);
    else
      unsetenv("PATH");
  }
  ScopedPath(const ScopedPath&) = delete;
  ScopedPath& operator=(const ScopedPath&) = delete;

 private:
  std::optional<std::string> old_;
};

TEST_F(GnuplotTest, WithoutGnuplotTheMessageSaysHowToRenderLater) {
  const std::string ext = vector_extension();  // probed before gnuplot goes away
  const fs::path script = dir_ / "fig.gp";
  write_text_file(script, two_format_script("fig", Canvas{}, "plot x"));
  const ScopedPath empty((dir_ / "no-programs").string());
  const FigureResult r = render_gnuplot(script, "fig", Rendering::Render);
  EXPECT_FALSE(r.rendered);
  EXPECT_EQ(r.message, "gnuplot not found; run `gnuplot fig.gp` in " + dir_.string());
  EXPECT_EQ(r.vector, dir_ / ("fig." + ext));
}

TEST_F(GnuplotTest, RendersThePngAndTheVectorFile) {
  if (!have_program("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
  const fs::path script = dir_ / "fig.gp";
  write_text_file(script, two_format_script("fig", Canvas{3, 2, 8}, "plot sin(x) title 'sin'"));
  const FigureResult r = render_gnuplot(script, "fig", Rendering::Render);
  EXPECT_TRUE(r.rendered) << r.message;
  EXPECT_EQ(r.message, "");
  EXPECT_GT(fs::file_size(r.png), 0u);
  EXPECT_GT(fs::file_size(r.vector), 0u);
  EXPECT_FALSE(fs::exists(dir_ / "fig.gnuplot-errors.txt"));
}

// A script gnuplot rejects: not rendered, gnuplot's own words in the message, and no figure of
// an earlier rendering left to pass for this one's.
TEST_F(GnuplotTest, AFailingScriptIsReportedWithGnuplotsErrors) {
  if (!have_program("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
  const fs::path script = dir_ / "fig.gp";
  testing::spit(dir_ / "fig.png", "an old figure");
  write_text_file(script, two_format_script("fig", Canvas{}, "plot no_such_function(x)"));
  const FigureResult r = render_gnuplot(script, "fig", Rendering::Render);
  EXPECT_FALSE(r.rendered);
  EXPECT_THAT(r.message, StartsWith("gnuplot failed: "));
  EXPECT_THAT(r.message, HasSubstr("no_such_function"));
  EXPECT_NE(testing::slurp(r.png), "an old figure");
}

}  // namespace
}  // namespace snakebot::report
