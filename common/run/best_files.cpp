#include "common/run/best_files.hpp"

#include <cstdio>
#include <numbers>

#include "common/base/parse_number.hpp"
#include "common/base/text_file.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/genome/infix.hpp"

namespace snakebot {

namespace fs = std::filesystem;

std::string describe_genome(const Genome& g) {
  const Tree h = simplify_for_reading(g.horizontal);
  const Tree v = simplify_for_reading(g.vertical, magnitude_bound(g.horizontal));
  const LrfParams p = decode(g.lrf);
  char lrf[256];
  std::snprintf(
      lrf, sizeof lrf, "LRF: orientation %.4f rad (%.1f deg), range %.1f cm, threshold %.4f rad\n",
      p.orientation_rad, p.orientation_rad * 180.0 / std::numbers::pi, p.range_cm, p.threshold_rad);
  return "horizontal = " + to_infix(h) + "\nvertical   = " + to_infix(v) + "\n" + lrf;
}

void write_best(const fs::path& dir, const Genome& best, double fitness) {
  write_genome_file((dir / kBestGenomeFile).string(), best);
  write_file_atomically((dir / kBestTextFile).string(),
                        "fitness " + format_double(fitness) + "\n" + describe_genome(best));
}

Genome read_best_genome(const fs::path& dir, const GenomeRules& rules) {
  return read_genome_file((dir / kBestGenomeFile).string(), rules);
}

std::optional<std::string> read_best_text(const fs::path& dir) {
  const fs::path path = dir / kBestTextFile;
  if (!fs::exists(path)) return std::nullopt;
  return read_text_file(path.string());
}

void write_hall_of_fame(const fs::path& dir, const HallOfFame& hall) {
  write_file_atomically((dir / kHallOfFameFile).string(), hall_of_fame_to_xml(hall));
}

HallOfFame read_hall_of_fame_file(const fs::path& path) {
  return hall_of_fame_from_xml(read_text_file(path.string()), path.string());
}

}  // namespace snakebot
