// A video (GIF or MP4) or a filmstrip (PNG) of one recorded trial, as its replay page shows it:
// headless Chromium draws the page's moments into sheets of tiles (the page's #sheet= address),
// one screenshot per sheet, and ffmpeg crops the sheets out of the screenshots, cuts the tiles
// apart and encodes them. Both programs are Debian packages (chromium, ffmpeg) found on PATH at
// run time. docs/manual.md, "Videos and filmstrips".
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "report/progress.hpp"

namespace snakebot::report {

enum class VideoFormat : std::uint8_t { Gif, Mp4 };

// The format a video file's extension names (.gif or .mp4, any case); InputError naming the
// option and the file otherwise.
VideoFormat video_format(const std::filesystem::path& file, const std::string& option);

// One frame's (or filmstrip tile's) size, pixels.
struct FrameSize {
  int width_px = 640;
  int height_px = 360;
};
inline constexpr int kMinFramePx = 16;
inline constexpr int kMaxFramePx = 3840;

// "WxH" as a frame size, each kMinFramePx..kMaxFramePx; InputError naming `option` otherwise.
FrameSize parse_frame_size(const std::string& text, const std::string& option);

// InputError unless `size` suits `format`: MP4 (H.264, 4:2:0) needs an even width and height.
void check_frame_size(const FrameSize& size, VideoFormat format, const std::string& option);

// The trial times (s) of a video's frames: one every `speed` / `fps` s of the trial, from 0 to
// `duration_s` (the end included when it falls on a frame), so the video lasts duration / speed s.
std::vector<double> video_frame_times(double duration_s, double fps, double speed);

// `n` trial times (s) evenly spread from 0 to `duration_s`, both ends included (n = 1: 0 alone).
std::vector<double> filmstrip_times(double duration_s, int n);

// How tiles go into the sheets Chromium draws: `cols` x `rows` tiles per sheet, every sheet the
// same size (ffmpeg cuts them all alike; the last one's unused tiles are dropped). A sheet stays
// within kMaxSheetPx each way: larger screenshots were slower per frame in headless Chromium.
inline constexpr int kMaxSheetPx = 4096;
struct SheetLayout {
  int cols = 1;
  int rows = 1;
  std::size_t per_sheet = 1;  // frames drawn in each sheet (the last may hold fewer)
  std::size_t sheets = 1;
};
// The layout of `frames` (>= 1) tiles of `size`, with `band_px` more below each row (labels).
SheetLayout sheet_layout(std::size_t frames, const FrameSize& size, int band_px = 0);

// What each tile says: nothing, the time and fitness so far in its corner (videos), or its time
// under it (filmstrips; the page's label band is kLabelBandPx high).
enum class TileLabel : std::uint8_t { None, Corner, Below };
inline constexpr int kLabelBandPx = 24;

// The page's address fragment (without '#') that draws `times` as one sheet of `layout`.
std::string sheet_fragment(const std::vector<double>& times, const SheetLayout& layout,
                           const FrameSize& size, TileLabel label);

// The programs found on PATH: Chromium (chromium or chromium-browser) and ffmpeg.
struct VideoTools {
  std::string chromium;
  std::string ffmpeg;
};
// Finds both; RuntimeFailure naming the missing program and the command that installs it.
VideoTools find_video_tools();

// Headless Chromium (Debian's 14x) shows a --window-size W x H window's page in a viewport some
// 90 pixels less high, and leaves the rest of the screenshot blank (measured: a 640 x 114 window
// drew 26 rows): the window is this much higher than the sheet, which ffmpeg crops out.
inline constexpr int kWindowSlackPx = 200;

// The shell command that screenshots `page` opened at #`fragment` into `png`, in a window of
// `window_w` x `window_h` pixels, with `profile` as Chromium's user folder; killed after
// `timeout_s` seconds (exit status 124).
std::string chromium_command(const std::string& chromium, const std::filesystem::path& page,
                             const std::string& fragment, int window_w, int window_h,
                             const std::filesystem::path& png, const std::filesystem::path& profile,
                             int timeout_s);

// The shell command that crops the `sheet_w` x `sheet_h` sheets from the top left of the
// screenshots (`sheet_pattern`, printf-style "sheet-%04d.png"), cuts them into `frames` frames
// of `layout` and encodes them at `fps` frames per second into `out` in `format`.
std::string ffmpeg_command(const std::string& ffmpeg, const std::string& sheet_pattern, int sheet_w,
                           int sheet_h, const SheetLayout& layout, std::size_t frames, double fps,
                           VideoFormat format, const std::filesystem::path& out);

// The shell command that crops the `w` x `h` top left of the PNG `in` into the PNG `out`.
std::string crop_png_command(const std::string& ffmpeg, const std::filesystem::path& in, int w,
                             int h, const std::filesystem::path& out);

struct VideoRequest {
  std::filesystem::path out;  // the .gif or .mp4 to write (replaced if it exists)
  VideoFormat format = VideoFormat::Gif;
  FrameSize size;
  double fps = 15.0;
  double speed = 1.0;  // trial seconds per video second
};
struct FilmstripRequest {
  std::filesystem::path out;  // the .png to write (replaced if it exists)
  FrameSize size;             // of each tile
  int frames = 6;
};

// Renders the video of the trial shown by `page_html` (a replay page) lasting `duration_s`, in a
// temporary folder removed afterwards; the file is written last, through a temporary file renamed
// over `out`. Progress (frames drawn of the total) on stderr as `display` says. RuntimeFailure
// naming the program that failed and quoting its output.
void render_video(const std::string& page_html, double duration_s, const VideoRequest& request,
                  const VideoTools& tools, ProgressDisplay display);

// The filmstrip: `frames` moments side by side in one PNG, each time under its tile (in rows
// when wider than kMaxSheetPx).
void render_filmstrip(const std::string& page_html, double duration_s,
                      const FilmstripRequest& request, const VideoTools& tools);

}  // namespace snakebot::report
