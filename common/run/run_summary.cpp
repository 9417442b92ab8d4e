#include "common/run/run_summary.hpp"

#include <algorithm>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"

namespace snakebot {

namespace fs = std::filesystem;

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

}  // namespace snakebot
