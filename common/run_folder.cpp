#include "common/run_folder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/checkpoint.hpp"
#include "common/config_reader.hpp"
#include "common/errors.hpp"
#include "common/genome_xml.hpp"
#include "common/infix.hpp"
#include "common/parse_number.hpp"
#include "common/text_file.hpp"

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

// --- stats.csv -------------------------------------------------------------------------------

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
        counts += (counts.empty() ? "" : " or ") + std::to_string(n);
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
      line += "," + std::to_string(v);
  } else {
    line += ",,,,";
  }
  if (r.figures) {
    const GenerationFigures& f = *r.figures;
    line += "," + std::to_string(f.evaluations) + "," + std::to_string(f.simulations) + "," +
            format_double(f.worst) + "," + std::to_string(f.distinct_genomes) + "," +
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

// --- summary.json ----------------------------------------------------------------------------

namespace {

using Json = nlohmann::ordered_json;

// A value on one line: arrays as "[a, b]" (nlohmann's dump() writes "[a,b]").
std::string one_line(const Json& v) {
  if (!v.is_array()) return v.dump();
  std::string out = "[";
  for (std::size_t k = 0; k < v.size(); ++k)
    out += (k ? ", " : "") + v[k].dump();
  return out + "]";
}

// The keys of a summary.json object, read by type and range; what is never read is unknown.
class SummaryFields {
 public:
  SummaryFields(const Json& object, const std::string& source) : j_(object), source_(source) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const Json* v = find(key);
    throw InputError(source_ + ": key \"" + excerpt(key) + "\" must be " + what +
                     (v ? ", not " + excerpt(one_line(*v)) : std::string(" (it is missing)")));
  }
  bool has(const std::string& key) const { return find(key) != nullptr; }

  std::uint64_t unsigned_integer(const std::string& key, std::uint64_t lo = 0,
                                 std::uint64_t hi = UINT64_MAX) {
    const Json* v = use(key);
    const std::string what = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    if (!v || !v->is_number_unsigned()) fail(key, what);
    const auto n = v->get<std::uint64_t>();
    if (n < lo || n > hi) fail(key, what);
    return n;
  }
  std::optional<std::uint64_t> optional_unsigned(const std::string& key) {
    if (!has(key)) return std::nullopt;
    return unsigned_integer(key);
  }
  double number(const std::string& key) {
    const Json* v = use(key);
    if (!v || !v->is_number()) fail(key, "a number");
    return v->get<double>();
  }
  bool boolean(const std::string& key) {
    const Json* v = use(key);
    if (!v || !v->is_boolean()) fail(key, "true or false");
    return v->get<bool>();
  }
  std::string text(const std::string& key, const std::string& what) {
    const Json* v = use(key);
    if (!v || !v->is_string()) fail(key, what);
    return v->get<std::string>();
  }
  std::vector<std::uint64_t> unsigned_list(const std::string& key) {
    const Json* v = use(key);
    const std::string what = "a non-empty list of integers from 0 to " + std::to_string(UINT64_MAX);
    if (!v || !v->is_array() || v->empty()) fail(key, what);
    std::vector<std::uint64_t> out;
    for (const Json& e : *v) {
      if (!e.is_number_unsigned()) fail(key, what);
      out.push_back(e.get<std::uint64_t>());
    }
    return out;
  }
  std::optional<double> optional_number(const std::string& key) {
    if (!has(key)) return std::nullopt;
    const Json* v = use(key);
    if (!v->is_number() || v->get<double>() < 0) fail(key, "a number, 0 or more");
    return v->get<double>();
  }
  // A list of numbers (0 or more) or nulls; empty when absent.
  std::vector<std::optional<double>> optional_number_list(const std::string& key) {
    if (!has(key)) return {};
    const Json* v = use(key);
    const std::string what = "a list of numbers (0 or more) or nulls";
    if (!v->is_array()) fail(key, what);
    std::vector<std::optional<double>> out;
    for (const Json& e : *v) {
      if (e.is_null()) {
        out.emplace_back();
        continue;
      }
      if (!e.is_number() || e.get<double>() < 0) fail(key, what);
      out.emplace_back(e.get<double>());
    }
    return out;
  }
  // Every key was read: an unknown one is an error, not a silent loss.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!used_.contains(it.key()))
        throw InputError(source_ + ": unknown key \"" + excerpt(it.key()) +
                         "\" (a summary.json of another program, or of a newer snakebot?)");
  }

 private:
  const Json* find(const std::string& key) const {
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const Json* use(const std::string& key) {
    used_.insert(key);
    return find(key);
  }

  const Json& j_;
  const std::string& source_;
  std::set<std::string> used_;
};

// The stage of `key` (1 or 2 in the file).
Stage stage_of(SummaryFields& f, const std::string& key) {
  return *stage_from_number(f.unsigned_integer(key, 1, 2));
}

}  // namespace

void set_incidents(RunSummary& s, const std::optional<Incidents>& totals) {
  if (!totals) {
    s.unstable_trials = s.escaped_trials = s.crossover_give_ups = s.mutation_give_ups =
        std::nullopt;
    return;
  }
  s.unstable_trials = totals->unstable_trials;
  s.escaped_trials = totals->escaped_trials;
  s.crossover_give_ups = totals->crossover_give_ups;
  s.mutation_give_ups = totals->mutation_give_ups;
}

std::string format_summary(const RunSummary& s) {
  Json j;
  j["status"] = name(s.status);
  j["approach"] = s.approach;
  j["seed"] = s.seed;
  j["best_fitness"] = s.best_fitness;
  j["stage"] = stage_number(s.stage);
  j["generation"] = s.generation;
  j["evaluations"] = s.evaluations;
  j["simulations"] = s.simulations;
  j["wall_seconds"] = s.wall_seconds;
  j["reached_target"] = s.reached_target;
  j["master_cpu_seconds"] = s.master_cpu_seconds;
  j["ranks"] = s.ranks;
  const auto optional = [&](const char* key, const std::optional<std::uint64_t>& v) {
    if (v) j[key] = *v;
  };
  optional("unstable_trials", s.unstable_trials);
  optional("escaped_trials", s.escaped_trials);
  optional("crossover_give_ups", s.crossover_give_ups);
  optional("mutation_give_ups", s.mutation_give_ups);
  optional("pool_size", s.pool_size);
  optional("pool_genomes", s.pool_genomes);
  if (const auto& b = s.best_trials) {
    j["best_stage"] = stage_number(b->stage);
    j["best_generation"] = b->generation;
    j["best_scene"] = name(b->scene.kind);
    j["best_terrain"] = name(b->scene.terrain);
    j["best_map_seed"] = b->scene.map_seed;
    j["best_trial_seeds"] = b->trial_seeds;
  }
  if (s.master_peak_rss_mib) j["master_peak_rss_mib"] = *s.master_peak_rss_mib;
  const auto list = [&](const char* key, const std::vector<std::optional<double>>& v) {
    if (v.empty()) return;
    Json a = Json::array();
    for (const auto& x : v)
      a.push_back(x ? Json(*x) : Json(nullptr));
    j[key] = std::move(a);
  };
  list("worker_peak_rss_mib", s.worker_peak_rss_mib);
  list("worker_cpu_seconds", s.worker_cpu_seconds);
  std::string text = "{\n";
  for (auto it = j.begin(); it != j.end(); ++it)
    text += (it == j.begin() ? "  " : ",\n  ") + Json(it.key()).dump() + ": " + one_line(*it);
  return text + "\n}\n";
}

RunSummary parse_summary(const std::string& text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.byte is 1-based: the character where parsing failed.
    const std::size_t at = std::min(text.size(), e.byte > 0 ? e.byte - 1 : 0);
    const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    std::string what = e.what();
    if (const auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    throw InputError(located(source, line, "not valid JSON: " + excerpt(what, 200)));
  }
  if (!j.is_object()) throw InputError(source + ": expected a JSON object { ... }");
  SummaryFields f(j, source);
  RunSummary s;
  const std::string status = f.text("status", "running, stopped or finished");
  const std::optional<RunStatus> st = run_status_from_name(status);
  if (!st) f.fail("status", "running, stopped or finished");
  s.status = *st;
  s.approach = f.text("approach", "an approach name (canonical, seeding, gt)");
  s.seed = f.unsigned_integer("seed");
  s.best_fitness = f.number("best_fitness");
  s.stage = stage_of(f, "stage");
  s.generation = static_cast<std::uint32_t>(f.unsigned_integer("generation", 0, UINT32_MAX));
  s.evaluations = f.unsigned_integer("evaluations");
  s.simulations = f.unsigned_integer("simulations");
  s.wall_seconds = f.number("wall_seconds");
  s.reached_target = f.boolean("reached_target");
  s.master_cpu_seconds = f.number("master_cpu_seconds");
  s.ranks = static_cast<int>(f.unsigned_integer("ranks", 1, INT32_MAX));
  s.unstable_trials = f.optional_unsigned("unstable_trials");
  s.escaped_trials = f.optional_unsigned("escaped_trials");
  s.crossover_give_ups = f.optional_unsigned("crossover_give_ups");
  s.mutation_give_ups = f.optional_unsigned("mutation_give_ups");
  s.pool_size = f.optional_unsigned("pool_size");
  s.pool_genomes = f.optional_unsigned("pool_genomes");
  // The best genome's trials come as a group (absent before there is a best genome, and in run
  // folders of older snakebots).
  if (f.has("best_stage") || f.has("best_generation") || f.has("best_trial_seeds")) {
    BestTrials b;
    b.stage = stage_of(f, "best_stage");
    b.generation = static_cast<std::uint32_t>(f.unsigned_integer("best_generation", 0, UINT32_MAX));
    const auto kind = scene_kind_from_name(f.text("best_scene", "plain or corridor"));
    if (!kind) f.fail("best_scene", "plain or corridor");
    const auto terrain = terrain_from_name(f.text("best_terrain", "smooth or rough"));
    if (!terrain) f.fail("best_terrain", "smooth or rough");
    b.scene = SceneSpec{*kind, *terrain, f.unsigned_integer("best_map_seed")};
    b.trial_seeds = f.unsigned_list("best_trial_seeds");
    s.best_trials = std::move(b);
  }
  s.master_peak_rss_mib = f.optional_number("master_peak_rss_mib");
  s.worker_peak_rss_mib = f.optional_number_list("worker_peak_rss_mib");
  s.worker_cpu_seconds = f.optional_number_list("worker_cpu_seconds");
  if (s.worker_peak_rss_mib.size() != s.worker_cpu_seconds.size())
    throw InputError(source + ": keys \"worker_peak_rss_mib\" and \"worker_cpu_seconds\" must " +
                     "list the same worker ranks, not " +
                     std::to_string(s.worker_peak_rss_mib.size()) + " and " +
                     std::to_string(s.worker_cpu_seconds.size()) + " values");
  f.finish();
  return s;
}

void write_summary(const fs::path& dir, const RunSummary& s) {
  write_file_atomically((dir / kSummaryFile).string(), format_summary(s));
}

std::optional<RunSummary> read_summary(const fs::path& dir) {
  const fs::path path = dir / kSummaryFile;
  if (!fs::exists(path)) return std::nullopt;
  return parse_summary(read_text_file(path.string()), path.string());
}

// --- best.xml, best.txt, config.toml ---------------------------------------------------------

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

void write_config_toml(const fs::path& dir, const std::string& text) {
  write_file_atomically((dir / kConfigFile).string(), text);
}

toml::table read_config_toml(const fs::path& dir) {
  const std::string path = (dir / kConfigFile).string();
  toml::table config = parse_toml_file(path);
  complete_legacy_config(config, read_text_file(path));
  return config;
}

void complete_legacy_config(toml::table& config, std::string_view text) {
  if (text.rfind(kConfigHeader, 0) != 0) return;
  // Each key added since, with the value that gives what the run did before it existed.
  const auto complete = [&config](const char* table, const char* key, const char* value) {
    if (!config.contains(table)) config.insert(table, toml::table{});
    toml::table* t = config[table].as_table();
    if (t != nullptr && !t->contains(key)) t->insert(key, value);
  };
  complete("scene", "preset", "easy-v1");
  complete("run", "pool_from", "last_generation");
}

// --- the process that writes a run folder --------------------------------------------------

namespace {

// The pause between two attempts at the lock of an exiting holder.
constexpr std::chrono::milliseconds kLockPoll{5};
// PF_EXITING in /proc/PID/stat's flags (include/linux/sched.h): the process is in do_exit().
constexpr unsigned long long kPfExiting = 0x4;
// SIGKILL's bit in /proc/PID/status's signal masks (bit N-1 for signal N).
constexpr unsigned long long kSigkillBit = 1ULL << (SIGKILL - 1);

// The holder named in DIR/run.lock ("PID HOST"); pid empty when the file names none.
struct LockHolder {
  std::string pid;
  std::string host;
};

LockHolder read_lock_holder(const std::string& path) {
  LockHolder h;
  try {
    std::istringstream text(read_text_file(path));
    // At most 9 digits: a number an int holds, as every pid does.
    if (text >> h.pid >> h.host && !h.pid.empty() && h.pid.size() <= 9 &&
        h.pid.find_first_not_of("0123456789") == std::string::npos)
      return h;
  } catch (const InputError&) {
    // Names no holder.
  }
  return {};
}

std::string this_host() {
  char host[256] = "?";
  ::gethostname(host, sizeof host - 1);
  host[sizeof host - 1] = '\0';
  return host;
}

// A holder on another host is taken as live: its /proc is not ours to read.
bool holder_exiting(const LockHolder& h) {
  return !h.pid.empty() && h.host == this_host() && process_is_exiting(std::stoi(h.pid));
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

InputError folder_in_use(const fs::path& dir, const std::string& path, const LockHolder& h,
                         const std::string& exiting_note) {
  const std::string holder = h.pid.empty() ? "another snakebot process"
                                           : "snakebot process " + h.pid + " on " + excerpt(h.host);
  return InputError(dir.string() + ": in use by " + holder + " (it holds " + path + ")" +
                    exiting_note +
                    "; a run folder takes one snakebot process at a time: wait for it to end, "
                    "or stop it (kill -TERM " +
                    (h.pid.empty() ? std::string("PID") : h.pid) + ") and resume");
}

}  // namespace

bool process_is_exiting(int pid) {
  const std::string proc = "/proc/" + std::to_string(pid);
  std::string stat;
  try {
    stat = read_text_file(proc + "/stat");
  } catch (const InputError&) {
    // No such process (any more).
    return !fs::exists(proc);
  }
  // "PID (COMM) STATE PPID PGRP SESSION TTY TPGID FLAGS ...": COMM may hold spaces and ')'.
  std::istringstream after(stat.substr(std::min(stat.rfind(')') + 1, stat.size())));
  std::string state;
  long long skip = 0;
  unsigned long long flags = 0;
  // Unreadable: it ended while being read, or the text is not what this reads (then live).
  if (!(after >> state >> skip >> skip >> skip >> skip >> skip >> flags)) return !fs::exists(proc);
  if (state == "Z" || state == "X" || (flags & kPfExiting) != 0) return true;
  std::string status;
  try {
    status = read_text_file(proc + "/status");
  } catch (const InputError&) {
    return !fs::exists(proc);
  }
  std::istringstream lines(status);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("SigPnd:", 0) != 0 && line.rfind("ShdPnd:", 0) != 0) continue;
    if ((std::strtoull(line.c_str() + 7, nullptr, 16) & kSigkillBit) != 0) return true;
  }
  return false;
}

RunFolderLock::RunFolderLock(const fs::path& dir, double exiting_wait_s, std::FILE* say) {
  const std::string path = (dir / kLockFile).string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw RuntimeFailure(path + ": cannot create the run folder's lock: " + std::strerror(errno));
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(exiting_wait_s));
  bool said = false;
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    if (why != EWOULDBLOCK) {
      ::close(fd_);
      fd_ = -1;
      throw RuntimeFailure(path + ": cannot lock the run folder: " + std::strerror(why));
    }
    // The holder wrote "PID HOST" into the file; read again at each attempt, since the holder
    // waited for may have been followed by another.
    const LockHolder holder = read_lock_holder(path);
    const bool exiting = holder_exiting(holder);
    if (!exiting || std::chrono::steady_clock::now() >= deadline) {
      ::close(fd_);
      fd_ = -1;
      throw folder_in_use(dir, path, holder,
                          exiting ? ", which is exiting but still held it after " +
                                        seconds_text(exiting_wait_s) + " of waiting"
                                  : "");
    }
    if (!said && say != nullptr) {
      std::fprintf(say,
                   "snakebot: waiting for process %s to release %s (it is exiting; at most %s)\n",
                   holder.pid.c_str(), dir.string().c_str(), seconds_text(exiting_wait_s).c_str());
      std::fflush(say);
      said = true;
    }
    std::this_thread::sleep_for(kLockPoll);
  }
  const std::string holder = std::to_string(::getpid()) + " " + this_host() + "\n";
  // Best effort: the flock is the lock; the text only names its holder to a second process.
  [[maybe_unused]] const bool named =
      ::ftruncate(fd_, 0) == 0 &&
      ::pwrite(fd_, holder.data(), holder.size(), 0) == static_cast<ssize_t>(holder.size());
}

RunFolderLock::~RunFolderLock() {
  // Closing the descriptor releases the lock.
  if (fd_ >= 0) ::close(fd_);
}

void check_new_run_folder(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return;
  const std::string where = "--out " + dir.string();
  if (!fs::is_directory(status))
    throw InputError(where + ": exists and is not a folder; give a new or an empty folder");
  for (const char* checkpoint : {kCheckpointFile, kPreviousCheckpointFile})
    if (fs::exists(dir / checkpoint))
      throw InputError(
          where + ": already holds a run (" + checkpoint +
          "); resume it with snakebot evolve --resume " + dir.string() +
          (std::string_view(checkpoint) == kPreviousCheckpointFile ? " --fallback-previous" : "") +
          ", or choose another --out");
  static const std::set<std::string> kRunFiles = {
      kConfigFile,  kStatsFile, kBestGenomeFile, kBestTextFile,           kPoolFile,      kLogFile,
      kSummaryFile, kLockFile,  kCheckpointFile, kPreviousCheckpointFile, kHallOfFameFile};
  std::vector<std::string> foreign;
  std::vector<std::string> run_files;  // beside the lock and temporary files
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const std::optional<std::string> target = temporary_file_target(name);
    if (kRunFiles.contains(target.value_or(name)) && (target || entry.is_regular_file(ec))) {
      if (!target && name != kLockFile) run_files.push_back(name);
      continue;
    }
    foreign.push_back(name);
  }
  // Run files without snakebot's config.toml are someone else's (a config.toml, a log.txt).
  const bool has_config = fs::is_regular_file(dir / kConfigFile);
  bool ours = run_files.empty();
  if (!run_files.empty() && has_config) {
    const std::string config = read_text_file((dir / kConfigFile).string());
    ours = config.rfind(std::string(kConfigHeader) + "\n", 0) == 0;
  }
  if (foreign.empty() && ours) return;
  // The first three names of a list, sorted, and how many more.
  const auto names = [](std::vector<std::string> all) {
    std::string list;
    std::sort(all.begin(), all.end());
    for (std::size_t i = 0; i < all.size() && i < 3; ++i)
      list += (i ? ", " : "") + excerpt(all[i]);
    if (all.size() > 3) list += " and " + std::to_string(all.size() - 3) + " more";
    return list;
  };
  const std::string held = !foreign.empty() ? names(foreign)
                           : has_config
                               ? std::string("a ") + kConfigFile + " snakebot did not write"
                               : names(run_files) + " but no " + kConfigFile + " snakebot wrote";
  throw InputError(where + ": exists and is not a run folder (it holds " + held +
                   "); a new run would overwrite its files: give a new or an empty folder");
}

// --- reading whole folders -------------------------------------------------------------------

bool is_run_folder(const fs::path& dir) {
  return fs::exists(dir / kSummaryFile) || fs::exists(dir / kConfigFile) ||
         fs::exists(dir / kCheckpointFile);
}

bool RunFolder::finished() const {
  return summary && summary->status == RunStatus::Finished && problem.empty();
}

std::string_view RunFolder::status_label() const {
  if (summary) return name(summary->status);
  return problem.empty() ? "no summary" : "unreadable";
}

namespace {

// gp.population_size of a config.toml table, if it has one.
std::optional<int> population_of(const toml::table& config, const std::string& source) {
  const toml::node* n = config["gp"]["population_size"].node();
  if (n == nullptr) return std::nullopt;
  const std::optional<std::int64_t> v = n->value<std::int64_t>();
  if (!v || *v < 1 || *v > INT32_MAX)
    throw InputError(located(source, static_cast<long>(n->source().begin.line),
                             "gp.population_size must be an integer >= 1"));
  return static_cast<int>(*v);
}

int arm_rank(const std::string& name) {
  if (name == "canonical") return 0;
  if (name == "seeding") return 1;
  if (name == "gt") return 2;
  return 3;
}

// The run folders DIR/ARM/run-NN of one arm folder, unread.
std::vector<std::pair<int, fs::path>> run_folders_in(const fs::path& arm_dir) {
  std::vector<std::pair<int, fs::path>> out;
  for (const auto& run : fs::directory_iterator(arm_dir))
    if (const auto index = run_folder_index(run.path().filename().string());
        index && run.is_directory())
      out.emplace_back(*index, run.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

RunFolder read_run_folder(const fs::path& dir, const std::string& arm, int index) {
  RunFolder rec;
  rec.dir = dir;
  rec.arm = arm;
  rec.index = index;
  try {
    rec.summary = read_summary(dir);
  } catch (const InputError& e) {
    rec.problem = e.what();
  }
  // stats.csv and config.toml of a damaged folder are still read for the figure, if they can be.
  try {
    if (fs::exists(dir / kStatsFile))
      rec.rows = read_stats(dir);
    else if (rec.summary && rec.summary->status == RunStatus::Finished)
      rec.problem = (dir / kStatsFile).string() + ": missing";
  } catch (const InputError& e) {
    if (rec.problem.empty()) rec.problem = e.what();
  }
  try {
    if (fs::exists(dir / kConfigFile))
      rec.population = population_of(read_config_toml(dir), (dir / kConfigFile).string());
  } catch (const InputError& e) {
    if (rec.problem.empty()) rec.problem = e.what();
  }
  return rec;
}

// --- the experiment folder -------------------------------------------------------------------

std::string run_folder_name(int run) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "run-%02d", run);
  return buf;
}

std::optional<int> run_folder_index(std::string_view name) {
  constexpr std::string_view prefix = "run-";
  if (name.size() <= prefix.size() || name.substr(0, prefix.size()) != prefix) return std::nullopt;
  const std::string_view digits = name.substr(prefix.size());
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return parse_number<int>(digits);
}

fs::path run_folder_path(const fs::path& experiment, const std::string& arm, int run) {
  return experiment / arm / run_folder_name(run);
}

bool is_experiment_folder(const fs::path& dir) {
  if (!fs::is_directory(dir)) return false;
  if (fs::exists(dir / kExperimentDesignFile)) return true;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_directory() && entry.path().filename() != "report" &&
        !run_folders_in(entry.path()).empty())
      return true;
  return false;
}

std::vector<RunFolderPlace> list_run_folders(const fs::path& dir) {
  std::vector<RunFolderPlace> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_directory() || entry.path().filename() == "report") continue;
    const std::string arm = entry.path().filename().string();
    for (const auto& [index, path] : run_folders_in(entry.path()))
      out.push_back(RunFolderPlace{arm, index, path});
  }
  std::sort(out.begin(), out.end(), [](const RunFolderPlace& a, const RunFolderPlace& b) {
    return std::tuple(arm_rank(a.arm), a.arm, a.index) <
           std::tuple(arm_rank(b.arm), b.arm, b.index);
  });
  return out;
}

ExperimentFolder read_experiment_folder(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": not a directory");
  ExperimentFolder ex;
  ex.dir = dir;
  for (const RunFolderPlace& place : list_run_folders(dir)) {
    if (ex.arms.empty() || ex.arms.back().name != place.arm) ex.arms.push_back({place.arm, {}});
    ex.arms.back().runs.push_back(read_run_folder(place.dir, place.arm, place.index));
  }
  if (ex.arms.empty())
    throw InputError(dir.string() + ": no run folders (expected DIR/<arm>/run-NN/)");
  return ex;
}

}  // namespace snakebot
