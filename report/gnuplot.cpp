#include "report/gnuplot.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"
#include "report/shell.hpp"

namespace snakebot::report {

std::string fmt(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

namespace fs = std::filesystem;

namespace {

// gnuplot's error output (the shell created the file before running it).
std::string error_text(const fs::path& p) {
  try {
    return read_text_file(p.string());
  } catch (const InputError& e) {
    return e.what();
  }
}

// `set terminal NAME` fails with a message when the terminal is not compiled in.
bool gnuplot_has_terminal(const char* name) {
  const std::string command =
      std::string("echo 'set terminal ") + name + "' | gnuplot >/dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

bool gnuplot_has_pngcairo() {
  static const bool has = gnuplot_has_terminal("pngcairo");
  return has;
}

bool gnuplot_has_pdfcairo() {
  static const bool has = gnuplot_has_terminal("pdfcairo");
  return has;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

void write_text_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw RuntimeFailure(path.string() + ": cannot be written");
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text)
    out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string vector_extension() {
  return gnuplot_has_pdfcairo() ? "pdf" : "svg";
}

std::string two_format_script(const std::string& stem, const Canvas& canvas,
                              const std::string& body, const std::string& datablocks) {
  const std::string vector = vector_extension();
  const double scale = kPngDpi / 72.0;  // cairo draws text and lines in points at 72 per inch
  const std::string width_px = std::to_string(static_cast<int>(canvas.width_in * kPngDpi + 0.5));
  const std::string height_px = std::to_string(static_cast<int>(canvas.height_in * kPngDpi + 0.5));
  const std::string font = "font 'Sans," + number(canvas.font_pt) + "'";
  const std::string png = gnuplot_has_pngcairo()
                              ? "set terminal pngcairo enhanced " + font + " fontscale " +
                                    number(scale) + " linewidth " + number(scale) + " pointscale " +
                                    number(scale) + " size " + width_px + "," + height_px
                              : "set terminal png enhanced size " + width_px + "," + height_px;
  const std::string vec =
      vector == "pdf"
          ? "set terminal pdfcairo enhanced " + font + " fontscale 1 linewidth 2 size " +
                number(canvas.width_in) + "in," + number(canvas.height_in) + "in"
          : "set terminal svg enhanced " + font + " size " +
                std::to_string(static_cast<int>(canvas.width_in * 72 + 0.5)) + "," +
                std::to_string(static_cast<int>(canvas.height_in * 72 + 0.5)) +
                " background '#ffffff'";
  std::string s = "# Renders " + stem + ".png and " + stem + "." + vector + ": gnuplot " + stem +
                  ".gp (in this folder).\n";
  s += datablocks;
  s += "do for [format in 'png " + vector + "'] {\nreset\n";
  s += "if (format eq 'png') {\n  " + png + "\n} else {\n  " + vec + "\n}\n";
  s += "set output '" + stem + ".'.format\n";
  s += body;
  if (!body.empty() && body.back() != '\n') s += '\n';
  s += "unset output\n}\n";
  return s;
}

std::string legend_plot(const std::vector<LegendEntry>& entries, std::size_t per_row) {
  const std::size_t rows = std::max<std::size_t>(1, (entries.size() + per_row - 1) / per_row);
  const double column = 0.98 / static_cast<double>(per_row);
  const auto point = [](double x, double y) { return number(x) + "," + number(y); };
  // The sample's length, in the legend's width: about a quarter inch whatever the columns.
  const double sample = per_row >= 3 ? 0.04 : per_row == 2 ? 0.06 : 0.09;
  std::string s = "unset border\nunset tics\nunset xlabel\nunset ylabel\nunset title\n";
  s += "unset key\nunset label\nunset arrow\nunset object\nset xrange [0:1]\nset yrange [0:1]\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    // In the legend plot's own coordinates, 0..1 both ways: the sample from x to x + sample.
    const double x = 0.02 + column * static_cast<double>(i % per_row);
    const double y = 1.0 - (static_cast<double>(i / per_row) + 0.5) / static_cast<double>(rows);
    const std::string colour = " lc rgb '" + e.colour + "'";
    switch (e.sample) {
      case LegendSample::Box:
        s += "set object rect from " + point(x, y - 0.2 / rows) + " to " +
             point(x + sample, y + 0.2 / rows) + " fc rgb '" + e.colour + "' fs solid noborder\n";
        break;
      case LegendSample::Line:
        s += "set arrow from " + point(x, y) + " to " + point(x + sample, y) + " nohead " +
             e.style + colour + "\n";
        break;
      case LegendSample::Point:
        s += "set label '' at " + point(x + sample / 2, y) + " point " + e.style + colour + "\n";
        break;
    }
    s += "set label " + gnuplot_quote(e.text) + " at " + point(x + sample + 0.01, y) +
         " left noenhanced font ',7'\n";
  }
  return s + "plot NaN notitle\n";
}

FigureResult render_gnuplot(const fs::path& script, const std::string& stem, Rendering rendering) {
  FigureResult r;
  const fs::path dir = script.parent_path();
  r.script = script;
  r.png = dir / (stem + ".png");
  r.vector = dir / (stem + "." + vector_extension());
  if (rendering == Rendering::ScriptsOnly) {
    r.message = "rendering not requested";
    return r;
  }
  if (!have_program("gnuplot")) {
    r.message =
        "gnuplot not found; run `gnuplot " + script.filename().string() + "` in " + dir.string();
    return r;
  }
  // Absolute: the command below runs gnuplot from the script's folder.
  const fs::path errors = fs::absolute(dir / (script.stem().string() + ".gnuplot-errors.txt"));
  std::error_code ec;
  fs::remove(r.png, ec);
  fs::remove(r.vector, ec);
  const std::string command = "cd " + shell_quote(dir.string()) + " && gnuplot " +
                              shell_quote(script.filename().string()) + " 2> " +
                              shell_quote(errors.string());
  const int status = std::system(command.c_str());
  for (const fs::path& p : {r.png, r.vector})
    if (status != 0 || !fs::exists(p) || fs::file_size(p) == 0) {
      r.message = "gnuplot failed: " + error_text(errors);
      return r;
    }
  fs::remove(errors, ec);
  r.rendered = true;
  return r;
}

}  // namespace snakebot::report
