// Rendering gnuplot scripts to PNG. The data and the script are always written; rendering is
// skipped (and said so) when asked to or when gnuplot is missing.
#pragma once

#include <filesystem>
#include <string>

namespace snakebot::report {

enum class Rendering { Render, ScriptsOnly };

struct FigureResult {
  std::filesystem::path png;     // the PNG (exists only if rendered)
  std::filesystem::path script;  // the gnuplot script beside it
  bool rendered = false;
  std::string message;  // why it was not rendered ("" if it was)
};

// The terminal line for PNGs: pngcairo if this gnuplot has it, else png (libgd). Width and height
// in pixels. Probed once per process.
std::string png_terminal(int width, int height);

// Runs `gnuplot script` in the script's folder; on failure returns its stderr in `message`.
FigureResult render_gnuplot(const std::filesystem::path& script, const std::filesystem::path& png,
                            Rendering rendering);

// Writes text to a file (replacing it); throws RuntimeFailure if it cannot.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace snakebot::report
