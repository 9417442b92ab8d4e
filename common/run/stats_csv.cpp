#include "common/run/stats_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <sstream>

#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/base/text_file.hpp"

namespace snakebot {

namespace fs = std::filesystem;

double round_to_milliseconds(double seconds) {
  return std::round(seconds * 1000.0) / 1000.0;
}

Incidents& Incidents::operator+=(const Incidents& o) {
  unstable_trials += o.unstable_trials;
  escaped_trials += o.escaped_trials;
  crossover_give_ups += o.crossover_give_ups;
  mutation_give_ups += o.mutation_give_ups;
  return *this;
}

namespace {

constexpr std::size_t kColumnsWithoutIncidents = 11;
constexpr std::size_t kColumnsWithoutFigures = 15;
constexpr std::size_t kColumns = 20;

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ','))
    cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// The column names, in order, of kStatsHeader.
const std::vector<std::string>& column_names() {
  static const std::vector<std::string> names = split_cells(kStatsHeader);
  return names;
}

// One row of `cells` (kColumnsWithoutIncidents, kColumnsWithoutFigures or kColumns of them) at
// `source`:`line`.
StatsRow parse_row(const std::vector<std::string>& cells, const std::string& source, long line) {
  const auto fail = [&](std::size_t c, const std::string& what) {
    throw InputError(located(source, line,
                             "column \"" + column_names()[c] + "\" must be " + what + ", not \"" +
                                 excerpt(cells[c]) + "\""));
  };
  const auto integer = [&](std::size_t c, std::uint64_t hi, const std::string& what) {
    const std::optional<std::uint64_t> v = parse_number<std::uint64_t>(cells[c]);
    if (!v || *v > hi) fail(c, what);
    return *v;
  };
  const auto real = [&](std::size_t c) {
    const std::optional<double> v = parse_number<double>(cells[c]);
    if (!v) fail(c, "a number");
    return *v;
  };
  StatsRow r;
  const std::optional<Stage> stage = stage_from_number(integer(0, 2, "1 or 2 (the stage)"));
  if (!stage) fail(0, "1 or 2 (the stage)");
  r.stage = *stage;
  r.generation = static_cast<std::uint32_t>(integer(1, UINT32_MAX, "a generation number >= 0"));
  r.evaluations = integer(2, UINT64_MAX, "a count >= 0");
  r.simulations = integer(3, UINT64_MAX, "a count >= 0");
  r.best = real(4);
  r.mean = real(5);
  r.median = real(6);
  r.std_dev = real(7);
  r.mean_tree_size = real(8);
  if (cells[9] != "0" && cells[9] != "1") fail(9, "0 (smooth terrain) or 1 (rough)");
  r.terrain = cells[9] == "1" ? Terrain::Rough : Terrain::Smooth;
  r.wall_seconds = real(10);
  // Cells [from, to) all empty: a row of an older snakebot, resumed by this one.
  const auto all_empty = [&](std::size_t from, std::size_t to) {
    return std::all_of(cells.begin() + static_cast<std::ptrdiff_t>(from),
                       cells.begin() + static_cast<std::ptrdiff_t>(to),
                       [](const std::string& c) { return c.empty(); });
  };
  if (cells.size() >= kColumnsWithoutFigures &&
      !all_empty(kColumnsWithoutIncidents, kColumnsWithoutFigures)) {
    const std::string what =
        "a count >= 0 (all four incident cells empty for a row of an "
        "older snakebot)";
    r.incidents = Incidents{integer(11, UINT64_MAX, what), integer(12, UINT64_MAX, what),
                            integer(13, UINT64_MAX, what), integer(14, UINT64_MAX, what)};
  }
  if (cells.size() == kColumns && !all_empty(kColumnsWithoutFigures, kColumns)) {
    const std::string what = "a count >= 0 (all five cells empty for a row of an older snakebot)";
    GenerationFigures f;
    f.evaluations = integer(15, UINT64_MAX, what);
    f.simulations = integer(16, UINT64_MAX, what);
    f.worst = real(17);
    f.distinct_genomes = integer(18, UINT64_MAX, what);
    f.mean_tree_depth = real(19);
    r.figures = f;
  }
  return r;
}

// The rows of `in` from line `line_no` + 1 on; `allowed` are the column counts a row may have.
std::vector<StatsRow> parse_lines(std::istream& in, const std::string& source, long line_no,
                                  std::initializer_list<std::size_t> allowed) {
  std::vector<StatsRow> rows;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_cells(line);
    if (std::find(allowed.begin(), allowed.end(), cells.size()) == allowed.end()) {
      std::string counts;
      for (std::size_t n : allowed)
        counts += std::string(counts.empty() ? "" : " or ") + std::to_string(n);
      throw InputError(
          located(source, line_no,
                  "expected " + counts + " columns, found " + std::to_string(cells.size())));
    }
    rows.push_back(parse_row(cells, source, line_no));
  }
  return rows;
}

}  // namespace

std::string format_stats_row(const StatsRow& r) {
  char head[96];
  std::snprintf(head, sizeof head, "%u,%u,%llu,%llu,", stage_number(r.stage), r.generation,
                static_cast<unsigned long long>(r.evaluations),
                static_cast<unsigned long long>(r.simulations));
  std::string line = head;
  for (double v : {r.best, r.mean, r.median, r.std_dev, r.mean_tree_size})
    line += format_double(v) + ",";
  line +=
      std::string(r.terrain == Terrain::Rough ? "1" : "0") + "," + format_double(r.wall_seconds);
  if (r.incidents) {
    const Incidents& i = *r.incidents;
    for (std::uint64_t v :
         {i.unstable_trials, i.escaped_trials, i.crossover_give_ups, i.mutation_give_ups})
      line += std::string(",") + std::to_string(v);
  } else {
    line += ",,,,";
  }
  if (r.figures) {
    const GenerationFigures& f = *r.figures;
    line += std::string(",") + std::to_string(f.evaluations) + "," + std::to_string(f.simulations) +
            "," + format_double(f.worst) + "," + std::to_string(f.distinct_genomes) + "," +
            format_double(f.mean_tree_depth);
  } else {
    line += ",,,,,";
  }
  return line + "\n";
}

std::string format_stats_csv(const std::vector<StatsRow>& rows) {
  std::string text = std::string(kStatsHeader) + "\n";
  for (const StatsRow& r : rows)
    text += format_stats_row(r);
  return text;
}

std::vector<StatsRow> parse_stats_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string header;
  if (!std::getline(in, header))
    throw InputError(
        located(source, 1, std::string("empty file, expected the header ") + kStatsHeader));
  if (!header.empty() && header.back() == '\r') header.pop_back();
  if (header == kStatsHeader) return parse_lines(in, source, 1, {kColumns});
  if (header == kStatsHeaderWithoutFigures)
    return parse_lines(in, source, 1, {kColumnsWithoutFigures});
  if (header == kStatsHeaderWithoutIncidents)
    return parse_lines(in, source, 1, {kColumnsWithoutIncidents});
  throw InputError(located(source, 1,
                           "the header must be " + std::string(kStatsHeader) +
                               " (or, from an older snakebot, without the last five or the last "
                               "nine columns), not " +
                               excerpt(header, 200)));
}

std::vector<StatsRow> parse_stats_rows(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return parse_lines(in, source, 0, {kColumnsWithoutIncidents, kColumnsWithoutFigures, kColumns});
}

std::optional<Incidents> total_incidents(const std::vector<StatsRow>& rows) {
  Incidents total;
  for (const StatsRow& r : rows) {
    if (!r.incidents) return std::nullopt;
    total += *r.incidents;
  }
  return total;
}

void write_stats(const fs::path& dir, const std::vector<StatsRow>& rows) {
  write_file_atomically((dir / kStatsFile).string(), format_stats_csv(rows));
}

std::vector<StatsRow> read_stats(const fs::path& dir) {
  const std::string path = (dir / kStatsFile).string();
  return parse_stats_csv(read_text_file(path), path);
}

}  // namespace snakebot
