// Figure 6's drawing: the data files, one x range for all panels, plots as high as their area's
// aspect (no wasted margin), small boxes drawn under tall ones, the replay page's colours, the
// exit and fitness 100, a legend of what is drawn only, start, end and time marks (labels thinned
// where the bot lingers), titles clear of the tics above, a wandering bot cut at the corridor,
// panel titles without seeds, PNG and PDF (or SVG).
#include "report/figure6.hpp"
#include "support/files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <sstream>
#include <utility>

#include "common/base/errors.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;

using testing::slurp;

Rendering available_rendering() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0 ? Rendering::Render
                                                                : Rendering::ScriptsOnly;
}

// A 16 s trial (400 steps of 40 ms) moving 0.2 m/s along x over a corridor of `length` metres.
TrajectoryPanel panel(const std::string& name, double length, bool small_boxes) {
  TrajectoryPanel p;
  p.name = name;
  p.title = name + " run-00: fitness 99.0";
  for (int i = 0; i <= 400; ++i) {
    const double t = i * 0.04;
    p.trajectory.push_back(
        {t, 0.2 * t, 0.3 + 0.05 * std::sin(t), 0.2 * t + 0.02, 0.3 + 0.1 * std::sin(t + 1)});
  }
  p.map.x_min = -0.2;
  p.map.x_max = length;
  p.map.y_min = -0.1;
  p.map.y_max = 0.7;
  p.map.exit_x = length - 0.3;
  p.map.fitness100_x = (length - 0.3) * 100 / 120;
  p.map.obstacles = {{ObstacleKind::Wall, 1.65, -0.05, 3.7, 0.1, 0.0},
                     {ObstacleKind::Wall, 1.65, 0.65, 3.7, 0.1, 0.0},
                     {ObstacleKind::TallBox, 1.1, 0.12, 0.2, 0.24, 0.0}};
  if (small_boxes)
    p.map.obstacles.push_back({ObstacleKind::SmallBox, 1.1, 0.1, 0.04, 0.04, std::numbers::pi / 4});
  return p;
}

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

double number_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  return at == std::string::npos ? std::nan("") : std::atof(text.c_str() + at + key.size());
}

class Figure6Test : public testing::ScratchDirTest {};

TEST_F(Figure6Test, WritesTrajectoryAndTheMapOfTheKindsPresent) {
  write_trajectory_figures(dir_, {panel("fig6_gt", 3.5, true)}, Rendering::ScriptsOnly);
  EXPECT_NE(slurp(dir_ / "fig6_gt.dat").find("\n16.0000 3.200000 "), std::string::npos);
  const std::string boxes = slurp(dir_ / "fig6_gt_map.dat");
  EXPECT_EQ(boxes.substr(0, boxes.find('\n')),
            "# obstacle footprints x y (metres); index 0 walls, 1 tall boxes, 2 small boxes");
  EXPECT_NE(boxes.find("1.000000 0.000000\n1.200000 0.000000\n1.200000 0.240000\n"),
            std::string::npos);

  // Without small boxes the map has no index for them, and nothing off the plot stands in.
  write_trajectory_figures(dir_, {panel("smooth", 3.5, false)}, Rendering::ScriptsOnly);
  const std::string smooth = slurp(dir_ / "smooth_map.dat");
  EXPECT_EQ(smooth.substr(0, smooth.find('\n')),
            "# obstacle footprints x y (metres); index 0 walls, 1 tall boxes");
  EXPECT_EQ(smooth.find("-1000"), std::string::npos) << smooth;
  EXPECT_EQ(slurp(dir_ / "smooth.gp").find("small boxes"), std::string::npos)
      << "the legend names only what is drawn";
  EXPECT_NE(slurp(dir_ / "fig6_gt.gp").find("'small boxes'"), std::string::npos);

  EXPECT_THROW(write_trajectory_figures(dir_, {TrajectoryPanel{"empty", "", {}, {}}},
                                        Rendering::ScriptsOnly),
               InputError);
}

TEST_F(Figure6Test, SmallBoxesAreDrawnBeforeTallBoxesAndWalls) {
  write_trajectory_figures(dir_, {panel("fig6_gt", 3.5, true)}, Rendering::ScriptsOnly);
  const std::string gp = slurp(dir_ / "fig6_gt.gp");
  const std::size_t small = gp.find("'fig6_gt_map.dat' index 2 ");
  const std::size_t tall = gp.find("'fig6_gt_map.dat' index 1 ");
  const std::size_t walls = gp.find("'fig6_gt_map.dat' index 0 ");
  const std::size_t path = gp.find("'fig6_gt.dat' using 2:3");
  ASSERT_NE(small, std::string::npos) << gp;
  EXPECT_LT(small, tall);
  EXPECT_LT(tall, walls);
  EXPECT_LT(walls, path) << "the paths over the obstacles";
}

TEST_F(Figure6Test, StartEndAndAMarkEveryTwoSeconds) {
  write_trajectory_figures(dir_, {panel("fig6_gt", 3.5, true)}, Rendering::ScriptsOnly);
  const std::string gp = slurp(dir_ / "fig6_gt.gp");
  // Start and end of the centre of mass, then the marks at 2, 4, ... 14 s (not at the end).
  EXPECT_NE(gp.find("$p0_ends << EOD\n0.000000 0.300000\n3.200000 "), std::string::npos) << gp;
  const std::string marks = gp.substr(gp.find("$p0_marks << EOD\n"));
  std::istringstream lines(marks.substr(0, marks.find("\nEOD\n")));
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> times;
  while (std::getline(lines, line))
    times.push_back(line.substr(0, line.find(' ')));
  EXPECT_EQ(times, (std::vector<std::string>{"2", "4", "6", "8", "10", "12", "14"}));
  EXPECT_NE(gp.find("\n4 0.800000 "), std::string::npos) << "the sample at 4 s: x = 0.8 m";
  EXPECT_EQ(time_mark_interval(16.0), 2.0);
  EXPECT_EQ(time_mark_interval(6.0), 1.0);
  for (const char* entry : {"'start'", "'end'", "'every 2 s (time, s)'", "'centre of mass'"})
    EXPECT_NE(gp.find(entry), std::string::npos) << entry;
}

TEST_F(Figure6Test, OneXRangeForEveryPanelAndNoWastedMargin) {
  const std::vector<TrajectoryPanel> panels = {panel("fig6_a", 3.5, true),
                                               panel("fig6_b", 7.3, false)};
  write_trajectory_figures(dir_, panels, Rendering::ScriptsOnly);
  write_stacked_trajectory_figure(dir_, "fig6", panels, Rendering::ScriptsOnly);
  for (const char* name : {"fig6_a.gp", "fig6_b.gp", "fig6.gp"}) {
    const std::string gp = slurp(dir_ / name);
    EXPECT_NE(gp.find("set xrange [-0.200000:7.300000]"), std::string::npos) << name << "\n" << gp;
    // The plot box has the area's aspect (a metre as long across as along): its width over its
    // height in inches is 7.5 m over 0.8 m.
    // The PNG's size, pixels at kPngDpi.
    const std::size_t size_at = gp.find("set terminal png");
    ASSERT_NE(size_at, std::string::npos) << gp;
    const std::size_t pixels_at = gp.find(" size ", size_at);
    ASSERT_NE(pixels_at, std::string::npos) << gp;
    const char* pixels = gp.c_str() + pixels_at + 6;
    const double width_in = std::atof(pixels) / kPngDpi;
    const double height_in = std::atof(std::strchr(pixels, ',') + 1) / kPngDpi;
    const double l = number_after(gp, "set lmargin at screen ");
    const double r = number_after(gp, "set rmargin at screen ");
    const double t = number_after(gp, "set tmargin at screen ");
    const double b = number_after(gp, "set bmargin at screen ");
    ASSERT_GT(width_in, 0) << gp;
    EXPECT_NEAR((r - l) * width_in / ((t - b) * height_in), 7.5 / 0.8, 0.01) << name;
    // No room above and below the plots beyond their titles, tic labels and the legend (the
    // plots are 0.66 in high; the figure was 2.5 in high for one panel before).
    EXPECT_LT(height_in, std::string(name) == "fig6.gp" ? 3.2 : 2.1) << name;
  }
  const std::string stacked = slurp(dir_ / "fig6.gp");
  EXPECT_NE(stacked.find("set title '(a) fig6_a run-00: fitness 99.0'"), std::string::npos);
  EXPECT_NE(stacked.find("set title '(b) fig6_b run-00: fitness 99.0'"), std::string::npos);
  // One legend, with the small boxes one panel has.
  EXPECT_EQ(stacked.find("'centre of mass'"), stacked.rfind("'centre of mass'"));
  EXPECT_NE(stacked.find("'small boxes'"), std::string::npos);
}

// The colours of the replay page (report/replay/viewer.js), so that the figure and the 3D view
// read alike: walls, tall boxes and the rough terrain's boxes, the exit and the line of fitness
// 100, both drawn where the map has them.
TEST_F(Figure6Test, ExitFitness100AndObstaclesInTheReplayPagesColours) {
  const std::string js = slurp(fs::path(SNAKEBOT_SOURCE_DIR) / "report/replay/viewer.js");
  const auto hex = [&](const std::string& key) {
    const std::size_t at = js.find(key);
    EXPECT_NE(at, std::string::npos) << key;
    return at == std::string::npos ? std::string() : "#" + js.substr(at + key.size(), 6);
  };
  const std::string wall = hex("wall: 0x"), tall = hex("tall_box: 0x"), rough = hex("rough: 0x");
  const std::string fitness100 = hex("way_m * 100 / 120, 0x"), exit = hex("exit_x_m, 0x");
  write_trajectory_figures(dir_, {panel("fig6_gt", 3.5, true)}, Rendering::ScriptsOnly);
  const std::string gp = slurp(dir_ / "fig6_gt.gp");
  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"0", wall}, {"1", tall}, {"2", rough}};
  for (const auto& [index, colour] : kinds)
    EXPECT_NE(gp.find("'fig6_gt_map.dat' index " + index + " with filledcurves closed fc rgb '" +
                      colour + "'"),
              std::string::npos)
        << index << " " << colour << "\n"
        << gp;
  // Vertical lines at the exit (x = 3.2 m) and at fitness 100 (100/120 of the way), across the
  // plot.
  EXPECT_NE(gp.find("set arrow from first 3.200000, graph 0 to first 3.200000, graph 1 nohead "
                    "front lw 1.5 lc rgb '" +
                    exit + "'"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("set arrow from first 2.666667, graph 0 to first 2.666667, graph 1 nohead "
                    "front lw 1.2 dt 2 lc rgb '" +
                    fitness100 + "'"),
            std::string::npos)
      << gp;
  for (const char* entry : {"'exit (fitness 120)'", "'fitness 100'"})
    EXPECT_NE(gp.find(entry), std::string::npos) << entry;

  // A map without them (the plain) draws neither, nor names them.
  TrajectoryPanel plain = panel("plain", 3.5, false);
  plain.map.exit_x.reset();
  plain.map.fitness100_x.reset();
  write_trajectory_figures(dir_, {plain}, Rendering::ScriptsOnly);
  const std::string none = slurp(dir_ / "plain.gp");
  EXPECT_EQ(none.find("set arrow from first"), std::string::npos);
  EXPECT_EQ(none.find("'fitness 100'"), std::string::npos);
}

// All panels share the x range: its tic labels only under the last plot, so that no title sits
// on the tic labels of the plot above it; between two plots, the title's band and the tic marks.
TEST_F(Figure6Test, TitlesClearOfTheTicksAbove) {
  const std::vector<TrajectoryPanel> panels = {
      panel("fig6_a", 3.5, true), panel("fig6_b", 3.5, false), panel("fig6_c", 3.5, false)};
  write_trajectory_figures(dir_, panels, Rendering::ScriptsOnly);
  write_stacked_trajectory_figure(dir_, "fig6", panels, Rendering::ScriptsOnly);
  const std::string gp = slurp(dir_ / "fig6.gp");
  std::vector<std::size_t> titles;
  for (std::size_t at = gp.find("set title '("); at != std::string::npos;
       at = gp.find("set title '(", at + 1))
    titles.push_back(at);
  ASSERT_EQ(titles.size(), 3u) << gp;
  for (std::size_t i = 0; i < titles.size(); ++i) {
    const std::size_t end = i + 1 < titles.size() ? titles[i + 1] : gp.find("unset border");
    const std::string panel_commands = gp.substr(titles[i], end - titles[i]);
    EXPECT_NE(
        panel_commands.find(i + 1 < titles.size() ? "set format x ''\n" : "set format x '%g'\n"),
        std::string::npos)
        << i << "\n"
        << panel_commands;
  }
  // From a plot's bottom to the next one's top, at least the title's 0.3 in (in the PNG's 150
  // pixels per inch).
  const std::size_t size_at = gp.find(" size ", gp.find("set terminal png"));
  const double height_in = std::atof(std::strchr(gp.c_str() + size_at + 6, ',') + 1) / kPngDpi;
  std::vector<double> t, b;
  for (std::size_t at = gp.find("set tmargin at screen "); at != std::string::npos;
       at = gp.find("set tmargin at screen ", at + 1))
    t.push_back(std::atof(gp.c_str() + at + 22));
  for (std::size_t at = gp.find("set bmargin at screen "); at != std::string::npos;
       at = gp.find("set bmargin at screen ", at + 1))
    b.push_back(std::atof(gp.c_str() + at + 22));
  ASSERT_EQ(t.size(), 4u) << "three plots and the legend";
  for (std::size_t i = 0; i + 1 < 3; ++i)
    EXPECT_GE((b[i] - t[i + 1]) * height_in, 0.35) << i;
}

// A bot that lingers has its time marks on one spot: one label names the span ("4–12"), the dots
// all stay; no two labels overlap.
TEST_F(Figure6Test, TimeLabelsAreThinnedWhereTheBotLingers) {
  TrajectoryPanel p = panel("fig6_gt", 3.5, false);
  for (TrajectorySample& s : p.trajectory) {
    // 0.2 m/s until 4 s, still until 12 s, then on.
    const double moving = s.time_s < 4 ? s.time_s : s.time_s < 12 ? 4 : s.time_s - 8;
    s.com_x = s.central_x = 0.2 * moving;
    s.com_y = s.central_y = 0.3;
  }
  write_trajectory_figures(dir_, {p}, Rendering::ScriptsOnly);
  const std::string gp = slurp(dir_ / "fig6_gt.gp");
  const auto block = [&](const std::string& name) {
    const std::size_t from = gp.find("$p0_" + name + " << EOD\n");
    EXPECT_NE(from, std::string::npos) << name;
    const std::size_t start = gp.find('\n', from) + 1;
    return gp.substr(start, gp.find("EOD\n", start) - start);
  };
  EXPECT_EQ(count_lines(block("marks")), 7u) << "a dot every 2 s, 2 to 14";
  EXPECT_EQ(block("labels"),
            "0.400000 0.300000 \"2\"\n0.800000 0.300000 \"4\u201312\"\n1.200000 0.300000 \"14\"\n");
  EXPECT_NE(gp.find("$p0_labels using 1:2:3 with labels boxed"), std::string::npos);

  // Directly: at 1 inch per metre, 6-pt labels 1 cm apart join; 0.5 m apart do not; a mark back
  // where an earlier label is keeps its dot only.
  const std::vector<TimeLabel> l =
      thin_time_labels({2, 4, 6, 8}, {0.0, 0.01, 0.5, 0.0}, {0, 0, 0, 0.01}, 1.0, 6.0);
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].text, "2\u20134");
  EXPECT_EQ(l[1].text, "6");
  EXPECT_EQ(l[1].x, 0.5);
}

// A bot that leaves the corridor (an open exit) is cut at the picture's edge, which stays the
// corridor's for every panel: a triangle where it leaves, the title says when and where it
// ended, no end square and no time mark outside.
TEST_F(Figure6Test, AWanderingBotIsCutAtTheCorridorAndSaysSo) {
  TrajectoryPanel wanders = panel("fig6_b", 3.5, false);
  for (TrajectorySample& s : wanders.trajectory)
    if (s.time_s > 10) {
      s.com_x = s.central_x = 2.0 + 2.0 * (s.time_s - 10);
      s.com_y = s.central_y = 0.3 - 0.4 * (s.time_s - 10);
    }
  const std::vector<TrajectoryPanel> panels = {panel("fig6_a", 3.5, false), wanders};
  write_trajectory_figures(dir_, panels, Rendering::ScriptsOnly);
  write_stacked_trajectory_figure(dir_, "fig6", panels, Rendering::ScriptsOnly);
  const std::string gp = slurp(dir_ / "fig6.gp");
  EXPECT_NE(gp.find("set xrange [-0.200000:3.500000]"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set title '(b) fig6_b run-00: fitness 99.0; leaves the picture at 10.8 s, "
                    "ends at (14.0, -2.1) m'"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("set title '(a) fig6_a run-00: fitness 99.0' "), std::string::npos);
  EXPECT_NE(gp.find("$p1_leaves << EOD\n"), std::string::npos);
  EXPECT_EQ(gp.find("$p0_leaves"), std::string::npos);
  const std::size_t ends = gp.find("$p1_ends << EOD\n");
  EXPECT_EQ(gp.substr(ends, gp.find("EOD\n", ends + 16) - ends),
            "$p1_ends << EOD\n0.000000 0.300000\n")
      << "the start only";
  const std::size_t marks = gp.find("$p1_marks << EOD\n");
  const std::string p1_marks = gp.substr(marks, gp.find("EOD\n", marks + 17) - marks);
  EXPECT_EQ(p1_marks.find("\n12 "), std::string::npos) << p1_marks;
  EXPECT_NE(p1_marks.find("\n10 "), std::string::npos) << p1_marks;
  for (const char* entry : {"'leaves the picture'", "'end'"})
    EXPECT_NE(gp.find(entry), std::string::npos) << entry;
  // Its own figure says so too, on the same range.
  const std::string own = slurp(dir_ / "fig6_b.gp");
  EXPECT_NE(own.find("set xrange [-0.200000:3.500000]"), std::string::npos);
  EXPECT_EQ(own.find("'end'"), std::string::npos) << "no end in the picture";
}

TEST_F(Figure6Test, RendersPngAndVectorFiles) {
  if (available_rendering() == Rendering::ScriptsOnly) GTEST_SKIP() << "gnuplot not installed";
  const std::vector<TrajectoryPanel> panels = {panel("fig6_a", 3.5, true),
                                               panel("fig6_b", 7.3, false)};
  const std::vector<FigureResult> f = write_trajectory_figures(dir_, panels, Rendering::Render);
  ASSERT_EQ(f.size(), 2u);
  const FigureResult stacked =
      write_stacked_trajectory_figure(dir_, "fig6", panels, Rendering::Render);
  for (const FigureResult& r : {f[0], f[1], stacked}) {
    ASSERT_TRUE(r.rendered) << r.message;
    EXPECT_EQ(slurp(r.png).substr(1, 3), "PNG");
    const std::string vector = slurp(r.vector);
    EXPECT_TRUE(vector.rfind("%PDF", 0) == 0 || vector.find("<svg") != std::string::npos)
        << r.vector;
    EXPECT_EQ(r.vector.stem(), r.png.stem());
  }
}

}  // namespace
}  // namespace snakebot::report
