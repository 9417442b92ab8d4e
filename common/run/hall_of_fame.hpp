// The hall of fame of a run (docs/formats.md "hall_of_fame.xml"): for each stage, the N best
// distinct genomes the run scored in it (distinct by genome_key() of their XML, as the evaluation
// cache and the stage-1 pool tell genomes apart), each with the evaluation that gave its best
// fitness: stage, generation, index in that population, scene, map seed and trial seeds, so that
// `snakebot eval` re-runs exactly that evaluation. Stages are kept apart because their fitness
// measures different things (progress on the plain, along the corridor). One XML element,
// <hall_of_fame>, is both the run folder's hall_of_fame.xml and a part of the checkpoint.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "common/genome/genome.hpp"
#include "common/genome/stage.hpp"
#include "common/trial/evolution_trials.hpp"
#include "common/trial/fitness_aggregate.hpp"
#include "common/trial/trial_spec.hpp"

namespace snakebot {

// The format version of <hall_of_fame> this code reads and writes.
inline constexpr int kHallOfFameFormatVersion = 1;
// run.hall_of_fame's range: at least 1, since the hall is where each stage's best is kept; at
// most 1000 (each entry is a genome in every checkpoint).
inline constexpr std::uint32_t kHallOfFameMinSize = 1;
inline constexpr std::uint32_t kHallOfFameMaxSize = 1000;

// One genome of the hall: its best evaluation so far in its stage.
struct HallOfFameEntry {
  Genome genome;
  double fitness = 0;                      // its trials' fitness combined by the run's aggregate
  Stage stage = Stage::Sensing;            // the stage that scored it
  std::uint32_t generation = 0;            // of that stage, from 0
  std::uint32_t index = 0;                 // its place in that generation's population, from 0
  SceneSpec scene;                         // kind, terrain, map seed of the generation's trials
  std::vector<std::uint64_t> trial_seeds;  // in trial order
  bool operator==(const HallOfFameEntry&) const = default;
};

// A stage and a generation of it.
struct GenerationPlace {
  Stage stage = Stage::Sensing;
  std::uint32_t generation = 0;
  bool operator==(const GenerationPlace&) const = default;
};

struct HallOfFame {
  std::uint32_t size = 10;  // N, the entries kept per stage (run.hall_of_fame)
  FitnessAggregate aggregate = FitnessAggregate::Mean;  // how an entry's trials combine
  // Set when the hall began after the run did: the run was resumed at this generation from a
  // checkpoint of a snakebot without a hall of fame, so earlier generations are not in it.
  std::optional<GenerationPlace> begins;
  // Stage 2 (the corridor: the run's result) first, then stage 1; in each, best first: fitness
  // descending, then the earliest generation and index.
  std::vector<HallOfFameEntry> entries;
  bool operator==(const HallOfFame&) const = default;

  // Adds the genomes of one evaluated generation (`fitness` per genome of `population`, scored on
  // `trials`) to the hall of `stage`: a genome not in it enters, one in it keeps the better of
  // its two evaluations (the earlier on a tie), and only the `size` best stay. Each stage's
  // entry 0 is then the genome the run's best.xml holds for that stage. True if the hall changed.
  bool add_generation(Stage stage, std::uint32_t generation, const std::vector<Genome>& population,
                      const std::vector<double>& fitness, const GenerationTrials& trials);
  // The entries of `stage`, best first.
  std::vector<HallOfFameEntry> of_stage(Stage stage) const;
  // The place of entry `i` among the entries of its stage (0 = the stage's best).
  std::size_t rank(std::size_t i) const;
};

// Appends <hall_of_fame version="1"> holding `hall` to `parent` (the checkpoint embeds it so).
void append_hall_of_fame(pugi::xml_node parent, const HallOfFame& hall);
// Reads a <hall_of_fame> element of a document parsed from `document_text` (for line numbers).
// Every attribute is checked (known, present, a number of its kind, within range), each entry's
// rank against its place, the stage order and the count per stage; InputError "source:line:
// what is wrong". Genomes are read with sensing on and kLargestTreeLimits.
HallOfFame hall_of_fame_from_node(const pugi::xml_node& element, const std::string& source,
                                  std::string_view document_text);

// The whole hall_of_fame.xml document, and its reading (InputError naming `source` and the line).
std::string hall_of_fame_to_xml(const HallOfFame& hall);
HallOfFame hall_of_fame_from_xml(std::string_view xml, const std::string& source);
// Whether `xml` is a hall-of-fame document (its root element is <hall_of_fame>); false for any
// other document, malformed ones included.
bool is_hall_of_fame_document(std::string_view xml);

}  // namespace snakebot
