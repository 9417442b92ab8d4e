#include "report/video.hpp"

#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"
#include "report/gnuplot.hpp"
#include "report/shell.hpp"

namespace snakebot::report {

namespace fs = std::filesystem;

namespace {

std::string number(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A folder of our own under the system's temporary folder, removed with everything in it when
// this goes out of scope: on success, on an error and on an exception alike.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix) {
    std::string pattern = (fs::temp_directory_path() / prefix).string();
    pattern.append("-XXXXXX");
    if (::mkdtemp(pattern.data()) == nullptr)
      throw RuntimeFailure("cannot create a temporary folder " + pattern + " for the frames");
    path_ = pattern;
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A file URL's path: unreserved characters and '/' as they are, every other byte %XX.
std::string url_path(const fs::path& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out = "file://";
  for (const unsigned char c : fs::absolute(path).string()) {
    if (std::isalnum(c) != 0 || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// Width and height of a PNG from its IHDR chunk, or {0, 0} when `path` is not a PNG.
FrameSize png_size(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char b[24] = {};
  in.read(reinterpret_cast<char*>(b), sizeof b);
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || !std::equal(signature, signature + 8, b) || std::string(b + 12, b + 16) != "IHDR")
    return {0, 0};
  const auto be32 = [&](int at) {
    return static_cast<int>((static_cast<unsigned>(b[at]) << 24) | (b[at + 1] << 16) |
                            (b[at + 2] << 8) | b[at + 3]);
  };
  return {be32(16), be32(20)};
}

std::string read_binary(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A message the page logged when it could not draw (viewer.js logs "snakebot replay: ...").
std::string page_error(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line))
    if (line.find(":CONSOLE") != std::string::npos &&
        line.find("snakebot replay: ") != std::string::npos)
      return line.substr(line.find("snakebot replay: "));
  return "";
}

// One screenshot of a sheet of `tiles` tiles, `sheet_w` x `sheet_h` pixels, checked: Chromium
// ran, the page logged no failure and the PNG has the window's size. Headless Chromium now and
// then never ends (seen once in some thirty runs here): killed after a time it never needed
// (the time a 66-tile sheet took on the loaded VM, three times over, plus a start), it is run
// once more with a fresh profile.
void screenshot(const VideoTools& tools, const fs::path& page, const std::string& fragment,
                int sheet_w, int sheet_h, std::size_t tiles, const fs::path& png,
                const fs::path& dir) {
  const int window_h = sheet_h + kWindowSlackPx;
  const int timeout_s = 120 + 2 * static_cast<int>(tiles);
  const int attempts = 2;
  for (int attempt = 1;; ++attempt) {
    const fs::path log = dir / ("chromium-" + std::to_string(attempt) + ".log");
    const fs::path profile = dir / ("profile-" + std::to_string(attempt));
    std::error_code ignored;
    fs::remove(png, ignored);
    const int status = run_logged(chromium_command(tools.chromium, page, fragment, sheet_w,
                                                   window_h, png, profile, timeout_s),
                                  log);
    fs::remove_all(profile, ignored);
    if (interrupted(status)) throw RuntimeFailure("interrupted while Chromium drew the frames");
    const std::string failed = page_error(log);
    if (!failed.empty())
      throw RuntimeFailure("the replay page could not draw the frames: " + failed);
    if (status == 124 && attempt < attempts) continue;
    const FrameSize got = png_size(png);
    if (status == 0 && got.width_px == sheet_w && got.height_px == window_h) return;
    std::string what = "chromium (" + tools.chromium + ") did not write the ";
    what.append(std::to_string(sheet_w)).append("x").append(std::to_string(window_h));
    what.append(" screenshot ").append(png.filename().string());
    what.append(status == 124 ? " in " + std::to_string(timeout_s) + " s, twice"
                              : " (exit status " + std::to_string(status) + ")");
    throw RuntimeFailure(what.append(": ").append(log_tail(log)));
  }
}

// Runs an ffmpeg command; RuntimeFailure quoting its errors when it fails.
void run_ffmpeg(const std::string& command, const fs::path& log, const fs::path& out) {
  const int status = run_logged(command, log);
  if (interrupted(status)) throw RuntimeFailure("interrupted while ffmpeg made " + out.string());
  if (status != 0)
    throw RuntimeFailure("ffmpeg failed (exit status " + std::to_string(status) + ") making " +
                         out.string() + ": " + log_tail(log));
}

// Writes the finished file `made` to `out` through a temporary file beside it, renamed over it.
void publish(const fs::path& made, const fs::path& out, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(made, ec) || fs::file_size(made, ec) == 0)
    throw RuntimeFailure(what + " was not made");
  write_file_atomically(out.string(), read_binary(made));
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

VideoFormat video_format(const fs::path& file, const std::string& option) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".gif") return VideoFormat::Gif;
  if (ext == ".mp4") return VideoFormat::Mp4;
  throw InputError(option + " " + file.string() +
                   ": the format comes from the file's extension, .gif or .mp4" +
                   (ext.empty() ? std::string(", and it has none") : ", not " + excerpt(ext)));
}

FrameSize parse_frame_size(const std::string& text, const std::string& option) {
  const std::size_t x = text.find('x');
  FrameSize size{0, 0};
  const auto whole_int = [](std::string_view s, int& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  const std::string_view all(text);
  if (x == std::string::npos || !whole_int(all.substr(0, x), size.width_px) ||
      !whole_int(all.substr(x + 1), size.height_px))
    throw InputError(option + " " + excerpt(text) + ": give WIDTHxHEIGHT in pixels, e.g. 640x360");
  for (const int v : {size.width_px, size.height_px})
    if (v < kMinFramePx || v > kMaxFramePx)
      throw InputError(option + " " + excerpt(text) + ": each side must be " +
                       std::to_string(kMinFramePx) + ".." + std::to_string(kMaxFramePx) +
                       " pixels");
  return size;
}

void check_frame_size(const FrameSize& size, VideoFormat format, const std::string& option) {
  if (format == VideoFormat::Mp4 && (size.width_px % 2 != 0 || size.height_px % 2 != 0))
    throw InputError(option + " " + std::to_string(size.width_px) + "x" +
                     std::to_string(size.height_px) +
                     ": an MP4 (H.264, 4:2:0) needs an even width and height");
}

std::vector<double> video_frame_times(double duration_s, double fps, double speed) {
  const double step = speed / fps;
  // The tolerance keeps the end when it falls on a frame (16 s at 15 fps: frame 240).
  const auto last = static_cast<std::size_t>(std::floor(std::max(duration_s, 0.0) / step + 1e-9));
  std::vector<double> times;
  times.reserve(last + 1);
  for (std::size_t i = 0; i <= last; ++i)
    times.push_back(std::min(static_cast<double>(i) * step, std::max(duration_s, 0.0)));
  return times;
}

std::vector<double> filmstrip_times(double duration_s, int n) {
  std::vector<double> times;
  for (int i = 0; i < n; ++i)
    times.push_back(n == 1 ? 0.0 : duration_s * i / (n - 1));
  return times;
}

SheetLayout sheet_layout(std::size_t frames, const FrameSize& size, int band_px) {
  const int cols_max = std::max(1, kMaxSheetPx / size.width_px);
  const int rows_max = std::max(1, kMaxSheetPx / (size.height_px + band_px));
  const std::size_t cap = static_cast<std::size_t>(cols_max) * static_cast<std::size_t>(rows_max);
  SheetLayout l;
  frames = std::max<std::size_t>(frames, 1);
  l.sheets = (frames + cap - 1) / cap;
  // Spread over the sheets: the last one is not left nearly empty.
  l.per_sheet = (frames + l.sheets - 1) / l.sheets;
  l.cols = static_cast<int>(std::min<std::size_t>(cols_max, l.per_sheet));
  l.rows = static_cast<int>((l.per_sheet + l.cols - 1) / l.cols);
  return l;
}

std::string sheet_fragment(const std::vector<double>& times, const SheetLayout& layout,
                           const FrameSize& size, TileLabel label) {
  std::string s = "sheet=";
  s.append(std::to_string(layout.cols)).append("x").append(std::to_string(layout.rows));
  s.append("&times=");
  for (std::size_t i = 0; i < times.size(); ++i)
    s.append(i == 0 ? "" : ",").append(number("%.4f", times[i]));
  s.append("&size=")
      .append(std::to_string(size.width_px))
      .append("x")
      .append(std::to_string(size.height_px));
  s.append("&label=").append(label == TileLabel::Corner  ? "corner"
                             : label == TileLabel::Below ? "below"
                                                         : "none");
  return s;
}

VideoTools find_video_tools() {
  VideoTools tools;
  for (const char* name : {"chromium", "chromium-browser"})
    if (tools.chromium.empty() && have_program(name)) tools.chromium = name;
  if (tools.chromium.empty())
    throw RuntimeFailure(
        "chromium not found: videos and filmstrips are drawn by headless Chromium; install it "
        "(apt-get install chromium, or ./scripts/install-deps.sh)");
  if (!have_program("ffmpeg"))
    throw RuntimeFailure(
        "ffmpeg not found: videos and filmstrips are cut and encoded by ffmpeg; install it "
        "(apt-get install ffmpeg, or ./scripts/install-deps.sh)");
  tools.ffmpeg = "ffmpeg";
  return tools;
}

std::string chromium_command(const std::string& chromium, const fs::path& page,
                             const std::string& fragment, int window_w, int window_h,
                             const fs::path& png, const fs::path& profile, int timeout_s) {
  // -k: a browser that ignores the TERM is killed 10 s later.
  std::string c = "timeout -k 10 ";
  c.append(std::to_string(timeout_s)).append(" ");
  c.append(shell_quote(chromium));
  // --no-sandbox: Chromium refuses to run as root with its sandbox, and the page loads nothing.
  // WebGL without a GPU: ANGLE on SwiftShader. --disable-gpu-compositing: screenshots of large
  // sheets took half the time (measured, docs/manual.md). Virtual time: the page's animation
  // frames run until the budget is spent, however slow the machine; the sheet is drawn in the
  // first one. The console goes to the log, where a failure of the page is looked for.
  c.append(
      " --headless --no-sandbox --no-first-run --disable-dev-shm-usage --use-angle=swiftshader"
      " --enable-unsafe-swiftshader --disable-gpu-compositing --hide-scrollbars"
      " --force-device-scale-factor=1 --virtual-time-budget=2000 --enable-logging=stderr --v=0");
  c.append(" --user-data-dir=").append(shell_quote(profile.string()));
  c.append(" --window-size=")
      .append(std::to_string(window_w))
      .append(",")
      .append(std::to_string(window_h));
  c.append(" --screenshot=").append(shell_quote(png.string()));
  std::string url = url_path(page);
  url.append("#").append(fragment);
  c.append(" ").append(shell_quote(url));
  return c;
}

std::string ffmpeg_command(const std::string& ffmpeg, const std::string& sheet_pattern, int sheet_w,
                           int sheet_h, const SheetLayout& layout, std::size_t frames, double fps,
                           VideoFormat format, const fs::path& out) {
  const std::string rate = number("%.6g", fps);
  std::string cut = "crop=";
  cut.append(std::to_string(sheet_w)).append(":").append(std::to_string(sheet_h)).append(":0:0,");
  cut.append("untile=");
  cut.append(std::to_string(layout.cols)).append("x").append(std::to_string(layout.rows));
  cut.append(",trim=end_frame=").append(std::to_string(frames));
  cut.append(",setpts=N/(").append(rate).append("*TB)");
  std::string c = shell_quote(ffmpeg);
  c.append(" -nostdin -hide_banner -loglevel error -y -framerate 1 -i ")
      .append(shell_quote(sheet_pattern));
  if (format == VideoFormat::Gif) {
    // One palette for the whole video, from every frame; ordered dithering keeps the floor's
    // gradient from crawling between frames and the file small.
    cut.append(",split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=bayer:")
        .append("bayer_scale=4");
    c.append(" -filter_complex ").append(shell_quote(cut));
    c.append(" -r ").append(rate).append(" -f gif ");
  } else {
    c.append(" -vf ").append(shell_quote(cut));
    c.append(" -r ").append(rate);
    c.append(" -c:v libx264 -pix_fmt yuv420p -crf 23 -preset medium -movflags +faststart -f mp4 ");
  }
  c.append(shell_quote(out.string()));
  return c;
}

std::string crop_png_command(const std::string& ffmpeg, const fs::path& in, int w, int h,
                             const fs::path& out) {
  std::string c = shell_quote(ffmpeg);
  c.append(" -nostdin -hide_banner -loglevel error -y -i ").append(shell_quote(in.string()));
  c.append(" -vf crop=").append(std::to_string(w)).append(":").append(std::to_string(h));
  c.append(":0:0 -frames:v 1 -f image2 -c:v png ").append(shell_quote(out.string()));
  return c;
}

void render_video(const std::string& page_html, double duration_s, const VideoRequest& request,
                  const VideoTools& tools, ProgressDisplay display) {
  const TempDir tmp("snakebot-video");
  const fs::path page = tmp.path() / "page.html";
  write_text_file(page, page_html);
  const std::vector<double> times = video_frame_times(duration_s, request.fps, request.speed);
  const SheetLayout layout = sheet_layout(times.size(), request.size);
  const auto start = std::chrono::steady_clock::now();
  Progress progress("replay: video", "frames", times.size(), display);
  for (std::size_t s = 0; s < layout.sheets; ++s) {
    const std::size_t from = s * layout.per_sheet;
    const std::size_t to = std::min(times.size(), from + layout.per_sheet);
    const std::vector<double> part(times.begin() + static_cast<std::ptrdiff_t>(from),
                                   times.begin() + static_cast<std::ptrdiff_t>(to));
    char name[32];
    std::snprintf(name, sizeof name, "sheet-%04zu.png", s);
    screenshot(tools, page, sheet_fragment(part, layout, request.size, TileLabel::Corner),
               layout.cols * request.size.width_px, layout.rows * request.size.height_px,
               part.size(), tmp.path() / name, tmp.path());
    if (progress.shown())
      progress.advance(to - from);
    else
      std::fprintf(stderr, "%s\n", progress.line(to, seconds_since(start)).c_str());
  }
  const fs::path made =
      tmp.path() / (request.format == VideoFormat::Gif ? "video.gif" : "video.mp4");
  run_ffmpeg(
      ffmpeg_command(tools.ffmpeg, (tmp.path() / "sheet-%04d.png").string(),
                     layout.cols * request.size.width_px, layout.rows * request.size.height_px,
                     layout, times.size(), request.fps, request.format, made),
      tmp.path() / "ffmpeg.log", request.out);
  publish(made, request.out, "the video " + request.out.string());
}

void render_filmstrip(const std::string& page_html, double duration_s,
                      const FilmstripRequest& request, const VideoTools& tools) {
  const TempDir tmp("snakebot-filmstrip");
  const fs::path page = tmp.path() / "page.html";
  write_text_file(page, page_html);
  const std::vector<double> times = filmstrip_times(duration_s, request.frames);
  // One sheet: side by side, in rows of at most kMaxSheetPx.
  SheetLayout layout;
  layout.cols = std::min(request.frames, std::max(1, kMaxSheetPx / request.size.width_px));
  layout.rows = (request.frames + layout.cols - 1) / layout.cols;
  layout.per_sheet = times.size();
  const int sheet_w = layout.cols * request.size.width_px;
  const int sheet_h = layout.rows * (request.size.height_px + kLabelBandPx);
  const fs::path shot = tmp.path() / "screenshot.png";
  screenshot(tools, page, sheet_fragment(times, layout, request.size, TileLabel::Below), sheet_w,
             sheet_h, times.size(), shot, tmp.path());
  const fs::path png = tmp.path() / "filmstrip.png";
  run_ffmpeg(crop_png_command(tools.ffmpeg, shot, sheet_w, sheet_h, png), tmp.path() / "ffmpeg.log",
             request.out);
  publish(png, request.out, "the filmstrip " + request.out.string());
}

}  // namespace snakebot::report
