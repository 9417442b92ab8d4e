// The hall of fame: what add_generation() keeps (checked against a brute force over every
// evaluation, and its entry 0 against the rule best.xml follows), its XML round trip, and the
// reader's refusal of every malformed file, naming the line.
#include "common/run/hall_of_fame.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "common/base/random.hpp"
#include "common/genome/genome_key.hpp"
#include "common/genome/genome_xml.hpp"
#include "support/input_error.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;
using testing::input_error_of;

Genome genome(double c) {
  Genome g;
  g.lrf.alleles = {1, 2, 3};
  g.horizontal = Tree{{{Symbol::Mul}, {Symbol::Constant, c}, {Symbol::Sin}, {Symbol::Time}}};
  g.vertical = Tree{{{Symbol::Add}, {Symbol::Adf}, {Symbol::Pi}}};
  return g;
}

GenerationTrials trials(std::uint64_t map, std::vector<std::uint64_t> seeds) {
  return GenerationTrials{SceneSpec{SceneKind::Corridor, Terrain::Rough, map}, std::move(seeds)};
}

GenerationTrials plain() {
  return GenerationTrials{SceneSpec{SceneKind::Plain, Terrain::Smooth, 1}, {42}};
}

HallOfFame hall(std::uint32_t size) {
  HallOfFame h;
  h.size = size;
  return h;
}

TEST(HallOfFame, KeepsTheBestDistinctGenomesOfEachStageBestFirst) {
  HallOfFame h = hall(3);
  // Genome 0.5 twice in one generation: one entry, the first index.
  EXPECT_TRUE(h.add_generation(Stage::Sensing, 0, {genome(0.5), genome(0.1), genome(0.5)},
                               {10, 20, 10}, trials(7, {1, 2})));
  ASSERT_EQ(h.entries.size(), 2u);
  EXPECT_EQ(h.entries[0].genome, genome(0.1));
  EXPECT_EQ(h.entries[0].fitness, 20);
  EXPECT_EQ(h.entries[1].index, 0u);
  EXPECT_EQ(h.entries[1].trial_seeds, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(h.entries[1].scene.map_seed, 7u);
  // Generation 1: 0.5 scored higher (its entry moves up with this evaluation), 0.1 lower (keeps
  // its earlier one), two new genomes of which only the better fits.
  EXPECT_TRUE(h.add_generation(Stage::Sensing, 1,
                               {genome(0.1), genome(0.5), genome(0.7), genome(0.9)}, {5, 30, 1, 15},
                               trials(8, {3, 4})));
  ASSERT_EQ(h.entries.size(), 3u);
  EXPECT_EQ(h.entries[0].genome, genome(0.5));
  EXPECT_EQ(h.entries[0].fitness, 30);
  EXPECT_EQ(h.entries[0].generation, 1u);
  EXPECT_EQ(h.entries[0].index, 1u);
  EXPECT_EQ(h.entries[0].scene.map_seed, 8u);
  EXPECT_EQ(h.entries[1].genome, genome(0.1));
  EXPECT_EQ(h.entries[1].generation, 0u);
  EXPECT_EQ(h.entries[1].trial_seeds, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(h.entries[2].genome, genome(0.9));
  // Nothing better: unchanged, and it says so.
  const HallOfFame before = h;
  EXPECT_FALSE(
      h.add_generation(Stage::Sensing, 2, {genome(0.5), genome(0.3)}, {30, 2}, trials(9, {5, 6})));
  EXPECT_EQ(h, before);
  // Stage 1 is kept apart, after stage 2, whatever its fitness.
  EXPECT_TRUE(
      h.add_generation(Stage::Locomotion, 0, {genome(0.5), genome(2)}, {100, 200}, plain()));
  ASSERT_EQ(h.entries.size(), 5u);
  EXPECT_EQ(h.entries[3].stage, Stage::Locomotion);
  EXPECT_EQ(h.entries[3].genome, genome(2));
  EXPECT_EQ(h.rank(3), 0u);
  EXPECT_EQ(h.rank(4), 1u);
  EXPECT_EQ(h.rank(2), 2u);
  EXPECT_EQ(h.of_stage(Stage::Sensing).size(), 3u);
  EXPECT_EQ(h.of_stage(Stage::Locomotion).front().scene.kind, SceneKind::Plain);
}

// What the hall must hold: per distinct genome its best evaluation (the earliest of equal ones),
// the `size` best of them, best first.
struct Evaluation {
  std::size_t genome;  // into the candidates
  double fitness;
  std::uint32_t generation, index;
};

bool before(const Evaluation& a, const Evaluation& b) {
  if (a.fitness != b.fitness) return a.fitness > b.fitness;
  if (a.generation != b.generation) return a.generation < b.generation;
  return a.index < b.index;
}

TEST(HallOfFame, IsTheBruteForceOverEveryEvaluationAndItsBestIsBestXmls) {
  std::vector<Genome> candidates;
  for (int i = 0; i < 12; ++i)
    candidates.push_back(genome(0.125 * i));
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng = derive_rng(seed, 0, 0, 0, StreamPurpose::Test);
    const std::uint32_t size = 1 + static_cast<std::uint32_t>(uniform_index(rng, 6));
    HallOfFame h = hall(size);
    std::vector<Evaluation> all;
    // best.xml's rule (master/run_records.cpp): the generation's first best, kept unless beaten.
    std::optional<Evaluation> best;
    for (std::uint32_t g = 0; g < 8; ++g) {
      std::vector<Genome> population;
      std::vector<double> fitness;
      std::map<std::size_t, double> scored;  // one fitness per genome in a generation
      for (std::uint32_t i = 0; i < 8; ++i) {
        const std::size_t c = uniform_index(rng, candidates.size());
        // Few values: ties everywhere.
        const double f =
            scored.try_emplace(c, static_cast<double>(uniform_index(rng, 5))).first->second;
        population.push_back(candidates[c]);
        fitness.push_back(f);
        all.push_back({c, f, g, i});
      }
      h.add_generation(Stage::Sensing, g, population, fitness, trials(g, {g}));
      const auto top = std::max_element(fitness.begin(), fitness.end());  // the first maximum
      const Evaluation first_best{0, *top, g, static_cast<std::uint32_t>(top - fitness.begin())};
      if (!best || first_best.fitness > best->fitness) best = first_best;
    }
    std::map<std::size_t, Evaluation> per_genome;
    for (const Evaluation& e : all) {
      auto [it, fresh] = per_genome.try_emplace(e.genome, e);
      if (!fresh && before(e, it->second)) it->second = e;
    }
    std::vector<Evaluation> expected;
    for (const auto& [c, e] : per_genome)
      expected.push_back(e);
    std::sort(expected.begin(), expected.end(), before);
    expected.resize(std::min<std::size_t>(expected.size(), size));
    ASSERT_EQ(h.entries.size(), expected.size()) << "seed " << seed;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_EQ(h.entries[k].genome, candidates[expected[k].genome]) << seed << " " << k;
      EXPECT_EQ(h.entries[k].fitness, expected[k].fitness) << seed << " " << k;
      EXPECT_EQ(h.entries[k].generation, expected[k].generation) << seed << " " << k;
      EXPECT_EQ(h.entries[k].index, expected[k].index) << seed << " " << k;
      EXPECT_EQ(h.entries[k].trial_seeds, std::vector<std::uint64_t>{expected[k].generation});
    }
    EXPECT_EQ(h.entries[0].fitness, best->fitness) << seed;
    EXPECT_EQ(h.entries[0].generation, best->generation) << seed;
    EXPECT_EQ(h.entries[0].index, best->index) << seed;
  }
}

HallOfFame sample() {
  HallOfFame h = hall(2);
  h.aggregate = FitnessAggregate::Median;
  h.add_generation(Stage::Locomotion, 3, {genome(1.0 / 3.0), genome(0.1)}, {0.1 + 0.2, 7}, plain());
  h.add_generation(Stage::Sensing, 4, {genome(0.25), genome(1e-300)}, {61.25, 99.5},
                   trials(18446744073709551615ull, {0, 18446744073709551615ull, 5}));
  return h;
}

TEST(HallOfFame, XmlRoundTripIsExact) {
  const HallOfFame h = sample();
  EXPECT_EQ(hall_of_fame_from_xml(hall_of_fame_to_xml(h), "h.xml"), h);
  HallOfFame begun = h;
  begun.begins = GenerationPlace{Stage::Locomotion, 3};
  const std::string text = hall_of_fame_to_xml(begun);
  EXPECT_THAT(text, HasSubstr("<hall_of_fame version=\"1\" size=\"2\" aggregate=\"median\" "
                              "begins_stage=\"1\" begins_generation=\"3\">"));
  EXPECT_THAT(text, HasSubstr("<entry stage=\"2\" rank=\"0\" fitness=\"99.5\" generation=\"4\" "
                              "index=\"1\" scene=\"corridor\" terrain=\"rough\" "
                              "map_seed=\"18446744073709551615\" "
                              "trial_seeds=\"0 18446744073709551615 5\">"));
  EXPECT_EQ(hall_of_fame_from_xml(text, "h.xml"), begun);
  EXPECT_TRUE(is_hall_of_fame_document(text));
  EXPECT_FALSE(is_hall_of_fame_document(genome_to_xml(genome(1))));
  EXPECT_FALSE(is_hall_of_fame_document("<hall_of_fame"));
}

// `text` with its first `from` replaced by `to` (which must be there).
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(HallOfFame, MalformedFilesAreRefusedNamingTheLine) {
  const std::string good = hall_of_fame_to_xml(sample());
  // Line 2 is <hall_of_fame>, line 3 the first entry; its genome begins on line 4.
  struct Case {
    std::string text;
    std::string says;
  };
  const std::vector<Case> cases = {
      {edited(good, "version=\"1\" size", "version=\"2\" size"),
       "h.xml:2: <hall_of_fame> attribute version=\"2\" is not an integer 1..1"},
      {edited(good, "size=\"2\"", "size=\"0\""),
       "h.xml:2: <hall_of_fame> attribute size=\"0\" is not an integer 1..1000"},
      {edited(good, "aggregate=\"median\"", "aggregate=\"max\""),
       "h.xml:2: <hall_of_fame> attribute aggregate=\"max\" is not one of mean, median, min"},
      {edited(good, "aggregate=\"median\"", "aggregate=\"median\" begins_stage=\"1\""),
       "h.xml:2: <hall_of_fame> takes begins_stage and begins_generation together or neither"},
      {edited(good, "<entry stage=\"2\" rank=\"0\"", "<entry stage=\"2\" rank=\"1\""),
       "h.xml:3: <entry> attribute rank=\"1\" is not its place 0 among the entries of its stage"},
      {edited(good, "<entry stage=\"2\" rank=\"0\"", "<entry stage=\"3\" rank=\"0\""),
       "h.xml:3: <entry> attribute stage=\"3\" is not one of 1, 2"},
      {edited(good, " index=\"1\"", ""), "h.xml:3: <entry> misses the attribute index"},
      {edited(good, " index=\"1\"", " index=\"1\" seed=\"2\""),
       "h.xml:3: <entry> has an unexpected attribute seed"},
      {edited(good, "fitness=\"99.5\"", "fitness=\"nan\""),
       "h.xml:3: <entry> attribute fitness=\"nan\" is not a finite decimal number >= 0"},
      {edited(good, "trial_seeds=\"0 ", "trial_seeds=\"0,"),
       "h.xml:3: <entry> attribute trial_seeds=\"0,18446744073709551615 5\" is not a list of "
       "integers separated by single spaces"},
      {edited(good, "scene=\"corridor\"", "scene=\"plain\""),
       "h.xml:3: <entry> of stage 2 has scene=\"plain\"; stage 2 is scored in the corridor"},
      {edited(good, "<genome version=\"2\">", "<genome version=\"2\" x=\"1\">"),
       "h.xml:4: <genome> has an unexpected attribute x"},
      {edited(good, "<genome version=\"2\">", "<pool/><genome version=\"2\">"),
       "h.xml:3: <entry> must hold exactly one <genome>, it holds 2 element(s)"},
      {edited(good, "<entry stage=\"2\"", "<stage stage=\"2\""),
       "h.xml:21: malformed XML: Start-end tags mismatch"},
      {good.substr(0, good.size() / 2), "h.xml:"},
      {edited(edited(good, "<hall_of_fame ", "<hall "), "</hall_of_fame>", "</hall>"),
       "h.xml:2: expected <hall_of_fame>, found <hall>"},
  };
  for (const Case& c : cases)
    EXPECT_THAT(input_error_of([&] { hall_of_fame_from_xml(c.text, "h.xml"); }), HasSubstr(c.says));
  // The writer's order: stage 2 first, each stage best first, at most `size` per stage.
  HallOfFame h = sample();
  std::swap(h.entries[0], h.entries[2]);
  EXPECT_THAT(input_error_of([&] { hall_of_fame_from_xml(hall_of_fame_to_xml(h), "h.xml"); }),
              HasSubstr("<entry> of stage 2 after one of stage 1"));
  h = sample();
  std::swap(h.entries[0], h.entries[1]);
  EXPECT_THAT(input_error_of([&] { hall_of_fame_from_xml(hall_of_fame_to_xml(h), "h.xml"); }),
              HasSubstr("<entry> rank 1 has a higher fitness than rank 0"));
  h = sample();
  h.size = 1;
  EXPECT_THAT(input_error_of([&] { hall_of_fame_from_xml(hall_of_fame_to_xml(h), "h.xml"); }),
              HasSubstr("<entry> rank 1: the hall keeps 1 per stage (size), ranks 0..0"));
}

}  // namespace
}  // namespace snakebot
