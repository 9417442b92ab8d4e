#include "common/run/hall_of_fame.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <map>

#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"

namespace snakebot {

namespace {

// A hall's genomes were checked under their run's rules when they were scored; reading them
// back, any run's limits must pass (as for a checkpoint's genomes).
const GenomeRules kHallRules{Sensing::On, kLargestTreeLimits};

// fitness.trials's range: an entry holds that many trial seeds.
constexpr std::size_t kMaxTrialSeeds = 1000;

// Best first: the higher fitness, then the earlier generation, then the lower index (so entry 0
// of a stage is the genome best.xml holds: the first evaluation that reached the best fitness).
bool better(const HallOfFameEntry& a, const HallOfFameEntry& b) {
  if (a.fitness != b.fitness) return a.fitness > b.fitness;
  if (a.generation != b.generation) return a.generation < b.generation;
  return a.index < b.index;
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (const std::uint64_t s : seeds) {
    if (!out.empty()) out += ' ';
    out += std::to_string(s);
  }
  return out;
}

// What a reader needs to say where a problem is.
struct Reader {
  const std::string& source;
  std::string_view text;

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const {
    throw InputError(located(source, line_of_offset(text, node.offset_debug()), what));
  }

  static std::string name(const pugi::xml_node& node) {
    std::string out(1, '<');
    out += excerpt(node.name());
    out += '>';
    return out;
  }

  // Only attributes of `allowed`, each once.
  void check_attributes(const pugi::xml_node& node,
                        std::initializer_list<std::string_view> allowed) const {
    for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute()) {
      if (std::find(allowed.begin(), allowed.end(), std::string_view(a.name())) == allowed.end()) {
        std::string list;
        for (const std::string_view n : allowed)
          list += (list.empty() ? "" : ", ") + std::string(n);
        fail(node, name(node) + " has an unexpected attribute " + excerpt(a.name()) +
                       " (allowed: " + list + ")");
      }
      for (pugi::xml_attribute b = a.next_attribute(); b; b = b.next_attribute())
        if (std::strcmp(a.name(), b.name()) == 0)
          fail(node, name(node) + " has attribute " + excerpt(a.name()) + " twice");
    }
  }

  std::string_view required(const pugi::xml_node& node, const char* attribute) const {
    const pugi::xml_attribute a = node.attribute(attribute);
    if (!a) fail(node, name(node) + " misses the attribute " + attribute);
    return a.value();
  }

  // An integer attribute in [lo, hi].
  std::uint64_t integer(const pugi::xml_node& node, const char* attribute, std::uint64_t lo,
                        std::uint64_t hi) const {
    const std::string_view value = required(node, attribute);
    const std::optional<std::uint64_t> v = parse_number<std::uint64_t>(value);
    if (!v || *v < lo || *v > hi)
      fail(node, name(node) + " attribute " + attribute + "=\"" + excerpt(value) +
                     "\" is not an integer " + std::to_string(lo) + ".." + std::to_string(hi));
    return *v;
  }

  // One of `names` (the attribute's text) as its value.
  template <class T>
  T choice(const pugi::xml_node& node, const char* attribute,
           std::optional<T> (*from)(std::string_view), const char* names) const {
    const std::string_view value = required(node, attribute);
    const std::optional<T> v = from(value);
    if (!v)
      fail(node, name(node) + " attribute " + attribute + "=\"" + excerpt(value) +
                     "\" is not one of " + names);
    return *v;
  }

  // The element children of `node`; text inside it is an error.
  std::vector<pugi::xml_node> children(const pugi::xml_node& node) const {
    std::vector<pugi::xml_node> out;
    for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
      if (c.type() == pugi::node_element) {
        out.push_back(c);
      } else if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
        const std::string_view v = c.value();
        if (v.find_first_not_of(" \t\r\n") != std::string_view::npos)
          fail(c, "unexpected text \"" + excerpt(v) + "\" inside " + name(node));
      }
    }
    return out;
  }
};

std::optional<Stage> stage_from_text(std::string_view text) {
  const std::optional<std::uint64_t> n = parse_number<std::uint64_t>(text);
  return n ? stage_from_number(*n) : std::nullopt;
}

HallOfFameEntry read_entry(const Reader& r, const pugi::xml_node& e) {
  r.check_attributes(e, {"stage", "rank", "generation", "index", "fitness", "scene", "terrain",
                         "map_seed", "trial_seeds"});
  HallOfFameEntry out;
  out.stage = r.choice<Stage>(e, "stage", &stage_from_text, "1, 2");
  out.generation = static_cast<std::uint32_t>(r.integer(e, "generation", 0, UINT32_MAX));
  out.index = static_cast<std::uint32_t>(r.integer(e, "index", 0, UINT32_MAX));
  const std::string_view fitness = r.required(e, "fitness");
  const std::optional<double> f = parse_number<double>(fitness);
  if (!f || !std::isfinite(*f) || *f < 0)
    r.fail(e, "<entry> attribute fitness=\"" + excerpt(fitness) +
                  "\" is not a finite decimal number >= 0");
  out.fitness = *f;
  out.scene.kind = r.choice<SceneKind>(e, "scene", &scene_kind_from_name, "plain, corridor");
  const SceneKind expected =
      out.stage == Stage::Locomotion ? SceneKind::Plain : SceneKind::Corridor;
  if (out.scene.kind != expected)
    r.fail(e, "<entry> of stage " + std::to_string(stage_number(out.stage)) + " has scene=\"" +
                  std::string(name(out.scene.kind)) + "\"; stage " +
                  std::to_string(stage_number(out.stage)) + " is scored " +
                  (expected == SceneKind::Plain ? "on the plain" : "in the corridor"));
  out.scene.terrain = r.choice<Terrain>(e, "terrain", &terrain_from_name, "smooth, rough");
  out.scene.map_seed = r.integer(e, "map_seed", 0, UINT64_MAX);
  const std::string_view seeds = r.required(e, "trial_seeds");
  std::size_t at = 0;
  while (at < seeds.size()) {
    const std::size_t end = std::min(seeds.find(' ', at), seeds.size());
    const std::optional<std::uint64_t> s = parse_number<std::uint64_t>(seeds.substr(at, end - at));
    if (!s)
      r.fail(e, "<entry> attribute trial_seeds=\"" + excerpt(seeds) +
                    "\" is not a list of integers separated by single spaces");
    out.trial_seeds.push_back(*s);
    at = end + 1;
  }
  if (out.trial_seeds.empty() || out.trial_seeds.size() > kMaxTrialSeeds)
    r.fail(e, "<entry> attribute trial_seeds holds " + std::to_string(out.trial_seeds.size()) +
                  " seeds, not 1.." + std::to_string(kMaxTrialSeeds));
  const std::vector<pugi::xml_node> parts = r.children(e);
  if (parts.size() != 1 || std::strcmp(parts.front().name(), "genome") != 0)
    r.fail(e, "<entry> must hold exactly one <genome>, it holds " + std::to_string(parts.size()) +
                  " element(s)");
  out.genome = genome_from_node(parts.front(), r.source, r.text, kHallRules);
  return out;
}

}  // namespace

bool HallOfFame::add_generation(Stage stage, std::uint32_t generation,
                                const std::vector<Genome>& population,
                                const std::vector<double>& fitness,
                                const GenerationTrials& trials) {
  const std::vector<HallOfFameEntry> before = of_stage(stage);
  std::vector<HallOfFameEntry> mine = before;
  std::map<GenomeKey, std::size_t> at;
  for (std::size_t i = 0; i < mine.size(); ++i)
    at.emplace(genome_key(genome_to_xml(mine[i].genome)), i);
  for (std::size_t i = 0; i < population.size(); ++i) {
    const GenomeKey key = genome_key(genome_to_xml(population[i]));
    const auto found = at.find(key);
    // A genome already in keeps its earlier evaluation unless this one is better.
    if (found != at.end() && !(fitness[i] > mine[found->second].fitness)) continue;
    HallOfFameEntry e{
        population[i], fitness[i],        stage, generation, static_cast<std::uint32_t>(i),
        trials.scene,  trials.trial_seeds};
    if (found == at.end()) {
      at.emplace(key, mine.size());
      mine.push_back(std::move(e));
    } else {
      mine[found->second] = std::move(e);
    }
  }
  std::sort(mine.begin(), mine.end(), better);
  if (mine.size() > size) mine.resize(size);
  if (mine == before) return false;
  std::vector<HallOfFameEntry> next;
  for (const Stage s : {Stage::Sensing, Stage::Locomotion}) {
    const std::vector<HallOfFameEntry> part = s == stage ? mine : of_stage(s);
    next.insert(next.end(), part.begin(), part.end());
  }
  entries = std::move(next);
  return true;
}

std::vector<HallOfFameEntry> HallOfFame::of_stage(Stage stage) const {
  std::vector<HallOfFameEntry> out;
  for (const HallOfFameEntry& e : entries)
    if (e.stage == stage) out.push_back(e);
  return out;
}

std::size_t HallOfFame::rank(std::size_t i) const {
  std::size_t r = 0;
  for (std::size_t j = 0; j < i; ++j)
    r += entries[j].stage == entries[i].stage ? 1 : 0;
  return r;
}

void append_hall_of_fame(pugi::xml_node parent, const HallOfFame& hall) {
  pugi::xml_node root = parent.append_child("hall_of_fame");
  root.append_attribute("version") = kHallOfFameFormatVersion;
  root.append_attribute("size") = hall.size;
  root.append_attribute("aggregate") = std::string(aggregate_name(hall.aggregate)).c_str();
  if (hall.begins) {
    root.append_attribute("begins_stage") = stage_number(hall.begins->stage);
    root.append_attribute("begins_generation") = hall.begins->generation;
  }
  for (std::size_t i = 0; i < hall.entries.size(); ++i) {
    const HallOfFameEntry& e = hall.entries[i];
    pugi::xml_node n = root.append_child("entry");
    n.append_attribute("stage") = stage_number(e.stage);
    n.append_attribute("rank") = std::to_string(hall.rank(i)).c_str();
    n.append_attribute("fitness") = format_double(e.fitness).c_str();
    n.append_attribute("generation") = e.generation;
    n.append_attribute("index") = e.index;
    n.append_attribute("scene") = std::string(name(e.scene.kind)).c_str();
    n.append_attribute("terrain") = std::string(name(e.scene.terrain)).c_str();
    n.append_attribute("map_seed") = std::to_string(e.scene.map_seed).c_str();
    n.append_attribute("trial_seeds") = seeds_text(e.trial_seeds).c_str();
    append_genome(n, e.genome);
  }
}

HallOfFame hall_of_fame_from_node(const pugi::xml_node& element, const std::string& source,
                                  std::string_view document_text) {
  const Reader r{source, document_text};
  if (std::strcmp(element.name(), "hall_of_fame") != 0)
    r.fail(element, "expected <hall_of_fame>, found " + Reader::name(element));
  r.check_attributes(element,
                     {"version", "size", "aggregate", "begins_stage", "begins_generation"});
  r.integer(element, "version", kHallOfFameFormatVersion, kHallOfFameFormatVersion);
  HallOfFame hall;
  hall.size = static_cast<std::uint32_t>(
      r.integer(element, "size", kHallOfFameMinSize, kHallOfFameMaxSize));
  hall.aggregate =
      r.choice<FitnessAggregate>(element, "aggregate", &aggregate_from_name, "mean, median, min");
  const bool stage_given = element.attribute("begins_stage");
  if (stage_given != static_cast<bool>(element.attribute("begins_generation")))
    r.fail(element, "<hall_of_fame> takes begins_stage and begins_generation together or neither");
  if (stage_given)
    hall.begins = GenerationPlace{
        r.choice<Stage>(element, "begins_stage", &stage_from_text, "1, 2"),
        static_cast<std::uint32_t>(r.integer(element, "begins_generation", 0, UINT32_MAX))};
  for (const pugi::xml_node& e : r.children(element)) {
    if (std::strcmp(e.name(), "entry") != 0)
      r.fail(e, "unexpected element " + Reader::name(e) + " in <hall_of_fame> (it holds <entry>)");
    HallOfFameEntry entry = read_entry(r, e);
    // The order the writer keeps: stage 2 first, each stage best first and at most `size`.
    if (!hall.entries.empty() &&
        stage_number(entry.stage) > stage_number(hall.entries.back().stage))
      r.fail(e, "<entry> of stage 2 after one of stage 1 (the stage-2 entries come first)");
    hall.entries.push_back(std::move(entry));
    const std::size_t rank = hall.rank(hall.entries.size() - 1);
    const std::string rank_text(r.required(e, "rank"));
    if (rank_text != std::to_string(rank))
      r.fail(e, "<entry> attribute rank=\"" + excerpt(rank_text) + "\" is not its place " +
                    std::to_string(rank) + " among the entries of its stage");
    if (rank >= hall.size)
      r.fail(e, "<entry> rank " + std::to_string(rank) + ": the hall keeps " +
                    std::to_string(hall.size) + " per stage (size), ranks 0.." +
                    std::to_string(hall.size - 1));
    if (rank > 0 && hall.entries.back().fitness > hall.entries[hall.entries.size() - 2].fitness)
      r.fail(e, "<entry> rank " + std::to_string(rank) + " has a higher fitness than rank " +
                    std::to_string(rank - 1) + " (each stage is best first)");
  }
  return hall;
}

std::string hall_of_fame_to_xml(const HallOfFame& hall) {
  pugi::xml_document doc;
  append_hall_of_fame(doc, hall);
  return xml_document_to_text(doc);
}

HallOfFame hall_of_fame_from_xml(std::string_view xml, const std::string& source) {
  pugi::xml_document doc;
  const pugi::xml_node root = parse_xml_document(doc, xml, source);
  return hall_of_fame_from_node(root, source, xml);
}

bool is_hall_of_fame_document(std::string_view xml) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_buffer(xml.data(), xml.size());
  return r && std::strcmp(doc.document_element().name(), "hall_of_fame") == 0;
}

}  // namespace snakebot
