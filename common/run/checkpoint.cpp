#include "common/run/checkpoint.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <pugixml.hpp>
#include <sstream>

#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/base/text_file.hpp"
#include "common/genome/genome_xml.hpp"

namespace snakebot {

namespace {

constexpr std::string_view kDigestMark = "<!-- snakebot-checkpoint-digest ";
// A checkpoint's genomes are read with the largest limits any config allows (a hand-edited tree
// nested 300 000 deep is refused here, not later by recursion or memory); the run's own limits,
// from the checkpoint's config, are checked by master/run_checkpoint.hpp.
const GenomeRules kCheckpointRules{Sensing::On, kLargestTreeLimits};

template <class T>
T number(std::string_view text, const std::string& what, const std::string& source) {
  const std::optional<T> v = parse_number<T>(text);
  if (!v)
    throw InputError(source + ": " + what + " = \"" + excerpt(text) + "\" is not a valid number");
  return *v;
}

void append_genomes(pugi::xml_node parent, const std::vector<Genome>& genomes,
                    const std::vector<double>& fitness) {
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    append_genome(parent, genomes[i]);
    parent.last_child().append_attribute("fitness").set_value(format_double(fitness[i]).c_str());
  }
}

void read_genomes(const pugi::xml_node& parent, const std::string& text, const std::string& source,
                  std::vector<Genome>& genomes, std::vector<double>& fitness) {
  for (pugi::xml_node g : parent.children("genome")) {
    genomes.push_back(genome_from_node(g, source, text, kCheckpointRules));
    fitness.push_back(number<double>(g.attribute("fitness").value(), "genome fitness", source));
  }
}

pugi::xml_node required(const pugi::xml_node& parent, const char* name, const std::string& source) {
  pugi::xml_node n = parent.child(name);
  if (!n) throw InputError(source + ": element <" + std::string(name) + "> is missing");
  return n;
}

// Why `text` is not a whole checkpoint as written (its digest line), or nothing if it is.
std::optional<std::string> digest_problem(const std::string& text) {
  // The digest comment comes last: without it the file was cut short.
  const auto mark = text.rfind(kDigestMark);
  if (mark == std::string::npos)
    return std::string("checkpoint is truncated or not a snakebot checkpoint (no digest line)");
  const std::string_view tail = std::string_view(text).substr(mark + kDigestMark.size());
  unsigned long long bytes = 0;
  unsigned long long hash = 0;
  if (std::sscanf(std::string(tail).c_str(), "bytes=%llu fnv1a64=%llx -->", &bytes, &hash) != 2)
    return std::string("checkpoint digest line is malformed");
  if (bytes != mark)
    return "checkpoint is truncated or altered (" + std::to_string(mark) +
           " bytes before the digest, " + std::to_string(bytes) + " expected)";
  if (fnv1a64(std::string_view(text).substr(0, mark)) != hash)
    return std::string("checkpoint is corrupt (its digest does not match its content)");
  return std::nullopt;
}

}  // namespace

bool checkpoint_intact(const std::string& text) {
  return !digest_problem(text).has_value();
}

std::string checkpoint_to_text(const CheckpointState& s) {
  pugi::xml_document doc;
  pugi::xml_node root = doc.append_child("checkpoint");
  root.append_attribute("version") = kCheckpointFormatVersion;
  pugi::xml_node state = root.append_child("state");
  state.append_attribute("stage") = stage_number(s.stage);
  state.append_attribute("generation") = s.generation;
  state.append_attribute("terrain") = std::string(name(s.terrain)).c_str();
  state.append_attribute("status") = std::string(name(s.status)).c_str();
  state.append_attribute("evaluations") = std::to_string(s.evaluations).c_str();
  state.append_attribute("simulations") = std::to_string(s.simulations).c_str();
  state.append_attribute("operator_give_ups") = std::to_string(s.operator_give_ups).c_str();
  state.append_attribute("wall_seconds") = format_double(s.wall_seconds).c_str();
  state.append_attribute("best_fitness") = format_double(s.best_fitness).c_str();
  state.append_attribute("best_generation") = s.best_generation;
  state.append_attribute("best_terrain") = std::string(name(s.best_terrain)).c_str();
  root.append_child("config").append_child(pugi::node_cdata).set_value(s.config_text.c_str());
  append_genomes(root.append_child("population"), s.population, s.fitness);
  append_genomes(root.append_child("pool"), s.pool, s.pool_fitness);
  pugi::xml_node best = root.append_child("best");
  if (s.best) append_genome(best, *s.best);
  root.append_child("stats").append_child(pugi::node_cdata).set_value(s.stats_rows.c_str());
  std::string cache;
  for (const CacheEntry& e : s.cache) {
    cache += to_hex(e.genome) + ' ' + std::string(name(e.scene.kind)) + ' ' +
             std::string(name(e.scene.terrain)) + ' ' + std::to_string(e.scene.map_seed) + ' ' +
             std::to_string(e.trial_seed) + ' ' + std::string(name(e.status)) + ' ' +
             format_double(e.fitness) + '\n';
  }
  root.append_child("cache").append_child(pugi::node_cdata).set_value(cache.c_str());
  if (s.hall_of_fame) append_hall_of_fame(root, *s.hall_of_fame);
  std::ostringstream os;
  doc.save(os, "  ", pugi::format_default, pugi::encoding_utf8);
  std::string body = os.str();
  char digest[96];
  std::snprintf(digest, sizeof digest, "bytes=%zu fnv1a64=%016llx -->\n", body.size(),
                static_cast<unsigned long long>(fnv1a64(body)));
  return body + std::string(kDigestMark) + digest;
}

CheckpointState checkpoint_from_text(const std::string& text, const std::string& source) {
  if (const std::optional<std::string> problem = digest_problem(text))
    throw InputError(source + ": " + *problem);
  const std::string body = text.substr(0, text.rfind(kDigestMark));

  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(body.data(), body.size());
  if (!parsed) throw InputError(source + ": malformed checkpoint XML: " + parsed.description());
  const pugi::xml_node root = doc.child("checkpoint");
  if (!root) throw InputError(source + ": not a snakebot checkpoint (no <checkpoint> element)");
  if (const int v = root.attribute("version").as_int(); v != kCheckpointFormatVersion)
    throw InputError(source + ": checkpoint format version " + std::to_string(v) +
                     ", this snakebot reads version " + std::to_string(kCheckpointFormatVersion) +
                     (v == 1 ? " (version 1 was written before the actuators were named as in the "
                               "paper, and its runs cannot be continued: start the run again)"
                             : ""));
  CheckpointState s;
  const pugi::xml_node state = required(root, "state", source);
  const std::optional<Stage> stage =
      stage_from_number(number<std::uint32_t>(state.attribute("stage").value(), "stage", source));
  if (!stage) throw InputError(source + ": stage must be 1 or 2");
  s.stage = *stage;
  s.generation = number<std::uint32_t>(state.attribute("generation").value(), "generation", source);
  const auto terrain = terrain_from_name(state.attribute("terrain").value());
  if (!terrain) throw InputError(source + ": unknown terrain in <state>");
  s.terrain = *terrain;
  // A run is stopped between sessions, never inside a checkpoint.
  const std::optional<RunStatus> status = run_status_from_name(state.attribute("status").value());
  if (!status || *status == RunStatus::Stopped)
    throw InputError(source + ": <state> status must be running or finished");
  s.status = *status;
  s.evaluations =
      number<std::uint64_t>(state.attribute("evaluations").value(), "evaluations", source);
  s.simulations =
      number<std::uint64_t>(state.attribute("simulations").value(), "simulations", source);
  s.operator_give_ups = number<std::uint64_t>(state.attribute("operator_give_ups").value(),
                                              "operator_give_ups", source);
  s.wall_seconds = number<double>(state.attribute("wall_seconds").value(), "wall_seconds", source);
  s.best_fitness = number<double>(state.attribute("best_fitness").value(), "best_fitness", source);
  if (!state.attribute("best_generation") || !state.attribute("best_terrain"))
    throw InputError(source +
                     ": <state> has no best_generation / best_terrain (a checkpoint of a snakebot "
                     "before trial policies; its run cannot be continued: start it again)");
  s.best_generation =
      number<std::uint32_t>(state.attribute("best_generation").value(), "best_generation", source);
  const auto best_terrain = terrain_from_name(state.attribute("best_terrain").value());
  if (!best_terrain) throw InputError(source + ": unknown best_terrain in <state>");
  s.best_terrain = *best_terrain;
  s.config_text = required(root, "config", source).text().get();
  read_genomes(required(root, "population", source), body, source, s.population, s.fitness);
  read_genomes(required(root, "pool", source), body, source, s.pool, s.pool_fitness);
  if (pugi::xml_node g = required(root, "best", source).child("genome"))
    s.best = genome_from_node(g, source, body, kCheckpointRules);
  s.stats_rows = required(root, "stats", source).text().get();
  std::istringstream cache(required(root, "cache", source).text().get());
  std::string line;
  while (std::getline(cache, line)) {
    if (line.empty()) continue;
    std::istringstream f(line);
    std::string key, kind, terr, map, seed, st, fit;
    f >> key >> kind >> terr >> map >> seed >> st >> fit;
    CacheEntry e;
    const auto k = scene_kind_from_name(kind);
    const auto t = terrain_from_name(terr);
    const auto ts = trial_status_from_name(st);
    if (!key_from_hex(key, e.genome) || !k || !t || !ts)
      throw InputError(source + ": malformed cache entry \"" + excerpt(line, 80) + "\"");
    e.scene = SceneSpec{*k, *t, number<std::uint64_t>(map, "cache map seed", source)};
    e.trial_seed = number<std::uint64_t>(seed, "cache trial seed", source);
    e.status = *ts;
    e.fitness = number<double>(fit, "cache fitness", source);
    s.cache.push_back(e);
  }
  if (const pugi::xml_node hall = root.child("hall_of_fame"))
    s.hall_of_fame = hall_of_fame_from_node(hall, source, body);
  return s;
}

CheckpointRotation write_checkpoint(const std::string& dir, const CheckpointState& s) {
  namespace fs = std::filesystem;
  const fs::path current = fs::path(dir) / kCheckpointFile;
  const fs::path previous = fs::path(dir) / kPreviousCheckpointFile;
  const std::string text = checkpoint_to_text(s);
  CheckpointRotation rotation = CheckpointRotation::First;
  // Keep the current checkpoint as the previous one: a copy (never a hard link, so that damage
  // to one file cannot reach the other) written atomically over the old previous one. Each step
  // replaces one file by a whole one, and checkpoint.xml stays whole throughout. Only an intact
  // one is copied: after a fallback, checkpoint.prev.xml is the only good checkpoint, and a crash
  // or a full disk before the new checkpoint.xml is complete would leave none.
  if (fs::exists(current)) {
    const std::string old = read_text_file(current.string());
    if (checkpoint_intact(old)) {
      write_file_atomically(previous.string(), old);
      rotation = CheckpointRotation::Kept;
    } else {
      rotation = CheckpointRotation::Damaged;
    }
  }
  write_file_atomically(current.string(), text);
  return rotation;
}

CheckpointState read_checkpoint(const std::string& path) {
  return checkpoint_from_text(read_text_file(path), path);
}

}  // namespace snakebot
