// Videos and filmstrips of a replay: which moments they show, how the moments go into the sheets
// Chromium draws, the commands that draw and encode them, and the checks of their options.
#include "report/video.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/base/errors.hpp"

namespace snakebot::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(VideoFormat, ComesFromTheExtension) {
  EXPECT_EQ(video_format("gait.gif", "--video"), VideoFormat::Gif);
  EXPECT_EQ(video_format("out/GAIT.GIF", "--video"), VideoFormat::Gif);
  EXPECT_EQ(video_format("gait.mp4", "--video"), VideoFormat::Mp4);
  try {
    video_format("gait.avi", "--video");
    FAIL() << "no error for .avi";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--video gait.avi"));
    EXPECT_THAT(e.what(), HasSubstr(".gif or .mp4"));
  }
  EXPECT_THROW(video_format("gait", "--video"), InputError);
}

TEST(FrameSize, IsWidthByHeightWithinLimits) {
  const FrameSize s = parse_frame_size("320x180", "--video-size");
  EXPECT_EQ(s.width_px, 320);
  EXPECT_EQ(s.height_px, 180);
  for (const char* bad : {"", "320", "320x", "x180", "320x180x2", "-320x180", "320 x180", "1e3x2",
                          "15x180", "320x3841", "99999999999x180"}) {
    try {
      parse_frame_size(bad, "--video-size");
      ADD_FAILURE() << "no error for '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--video-size")) << bad;
    }
  }
  // H.264 in 4:2:0 halves both sides: an MP4 needs them even, a GIF does not.
  EXPECT_THROW(check_frame_size({321, 180}, VideoFormat::Mp4, "--video-size"), InputError);
  EXPECT_THROW(check_frame_size({320, 181}, VideoFormat::Mp4, "--video-size"), InputError);
  EXPECT_NO_THROW(check_frame_size({321, 181}, VideoFormat::Gif, "--video-size"));
  EXPECT_NO_THROW(check_frame_size({320, 180}, VideoFormat::Mp4, "--video-size"));
}

TEST(VideoFrameTimes, OneFrameEverySpeedOverFpsSecondsEndIncluded) {
  const std::vector<double> t = video_frame_times(16.0, 15.0, 1.0);
  ASSERT_EQ(t.size(), 241u);  // 0 .. 16 s, the end on frame 240
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t[1], 1.0 / 15.0);
  EXPECT_DOUBLE_EQ(t.back(), 16.0);
  // Twice as fast: every other moment, half as many frames.
  const std::vector<double> fast = video_frame_times(16.0, 15.0, 2.0);
  ASSERT_EQ(fast.size(), 121u);
  EXPECT_DOUBLE_EQ(fast[1], 2.0 / 15.0);
  EXPECT_DOUBLE_EQ(fast.back(), 16.0);
  // An end between two frames is not shown: 7 fps over 2.5 s is 0 .. 17/7 s.
  const std::vector<double> odd = video_frame_times(2.5, 7.0, 1.0);
  ASSERT_EQ(odd.size(), 18u);
  EXPECT_LT(odd.back(), 2.5);
  for (std::size_t i = 1; i < t.size(); ++i)
    EXPECT_GT(t[i], t[i - 1]);
  EXPECT_EQ(video_frame_times(0.0, 15.0, 1.0), std::vector<double>{0.0});
}

TEST(FilmstripTimes, EvenlyFromStartToEnd) {
  const std::vector<double> t = filmstrip_times(16.0, 6);
  ASSERT_EQ(t.size(), 6u);
  for (int i = 0; i < 6; ++i)
    EXPECT_DOUBLE_EQ(t[i], 3.2 * i);
  EXPECT_EQ(filmstrip_times(16.0, 1), std::vector<double>{0.0});
  EXPECT_EQ(filmstrip_times(16.0, 2), (std::vector<double>{0.0, 16.0}));
}

TEST(SheetLayout, FitsTheLimitAndHoldsEveryFrame) {
  const SheetLayout l = sheet_layout(241, {640, 360});
  EXPECT_EQ(l.cols, 6);
  EXPECT_EQ(l.rows, 11);
  EXPECT_EQ(l.sheets, 4u);
  EXPECT_EQ(l.per_sheet, 61u);  // 241 over 4 sheets, not 66 + 66 + 66 + 43
  for (const FrameSize size : {FrameSize{16, 16}, FrameSize{640, 360}, FrameSize{3840, 3840},
                               FrameSize{1000, 17}, FrameSize{4000 / 3, 2000}})
    for (const std::size_t frames : {1u, 2u, 7u, 66u, 241u, 1921u}) {
      const SheetLayout s = sheet_layout(frames, size);
      EXPECT_LE(s.cols * size.width_px, std::max(kMaxSheetPx, size.width_px));
      EXPECT_LE(s.rows * size.height_px, std::max(kMaxSheetPx, size.height_px));
      EXPECT_LE(s.per_sheet, static_cast<std::size_t>(s.cols * s.rows));
      EXPECT_GE(s.sheets * s.per_sheet, frames);
      EXPECT_LT((s.sheets - 1) * s.per_sheet, frames);
    }
  // A few frames: one row of them, no empty tile.
  const SheetLayout few = sheet_layout(5, {320, 180});
  EXPECT_EQ(few.cols, 5);
  EXPECT_EQ(few.rows, 1);
  EXPECT_EQ(few.sheets, 1u);
}

TEST(SheetFragment, NamesLayoutTimesSizeAndLabel) {
  SheetLayout l;
  l.cols = 3;
  l.rows = 2;
  EXPECT_EQ(sheet_fragment({0.0, 1.0 / 3.0, 16.0}, l, {320, 180}, TileLabel::Corner),
            "sheet=3x2&times=0.0000,0.3333,16.0000&size=320x180&label=corner");
  EXPECT_THAT(sheet_fragment({0.0}, l, {320, 180}, TileLabel::Below), HasSubstr("&label=below"));
}

TEST(Commands, ChromiumScreenshotsTheSheetOfAQuotedPage) {
  const std::string c = chromium_command("chromium", "/tmp/a b/page.html", "sheet=1x1&times=0", 640,
                                         360, "/tmp/a b/s.png", "/tmp/a b/profile", 150);
  EXPECT_THAT(c, HasSubstr("timeout -k 10 150 'chromium'"));
  EXPECT_THAT(c, HasSubstr("'chromium' --headless"));
  EXPECT_THAT(c, HasSubstr("--window-size=640,360"));
  EXPECT_THAT(c, HasSubstr("--screenshot='/tmp/a b/s.png'"));
  EXPECT_THAT(c, HasSubstr("'file:///tmp/a%20b/page.html#sheet=1x1&times=0'"));
  EXPECT_THAT(c, HasSubstr("--user-data-dir='/tmp/a b/profile'"));
}

TEST(Commands, FfmpegCutsTheTilesAndEncodesByFormat) {
  SheetLayout l;
  l.cols = 6;
  l.rows = 11;
  const std::string gif = ffmpeg_command("ffmpeg", "/t/sheet-%04d.png", 3840, 3960, l, 241, 15,
                                         VideoFormat::Gif, "/t/v.gif");
  EXPECT_THAT(gif, HasSubstr("crop=3840:3960:0:0,untile=6x11,trim=end_frame=241,setpts=N/(15*TB)"));
  EXPECT_THAT(gif, HasSubstr("palettegen"));
  EXPECT_THAT(gif, HasSubstr("-f gif '/t/v.gif'"));
  EXPECT_THAT(gif, Not(HasSubstr("libx264")));
  const std::string mp4 = ffmpeg_command("ffmpeg", "/t/sheet-%04d.png", 3840, 3960, l, 10, 12.5,
                                         VideoFormat::Mp4, "/t/v.mp4");
  EXPECT_THAT(mp4, HasSubstr("trim=end_frame=10,setpts=N/(12.5*TB)"));
  EXPECT_THAT(mp4, HasSubstr("-c:v libx264 -pix_fmt yuv420p"));
  EXPECT_THAT(mp4, HasSubstr("-f mp4 '/t/v.mp4'"));
  EXPECT_THAT(crop_png_command("ffmpeg", "/t/s.png", 640, 114, "/t/f.png"),
              HasSubstr("-vf crop=640:114:0:0 -frames:v 1 -f image2 -c:v png '/t/f.png'"));
}

}  // namespace
}  // namespace snakebot::report
