// The genome files of a run folder (docs/formats.md "The run folder"): best.xml and best.txt (the
// best genome so far) and hall_of_fame.xml (common/run/hall_of_fame.hpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "common/genome/genome.hpp"
#include "common/genome/genome_rules.hpp"
#include "common/run/hall_of_fame.hpp"

namespace snakebot {

inline constexpr const char* kBestGenomeFile = "best.xml";
inline constexpr const char* kBestTextFile = "best.txt";
inline constexpr const char* kHallOfFameFile = "hall_of_fame.xml";

// Human-readable text of a genome: both trees simplified, LRF decoded with units.
std::string describe_genome(const Genome& g);
// best.xml (the genome) and best.txt ("fitness F", then describe_genome()), each atomically.
void write_best(const std::filesystem::path& dir, const Genome& best, double fitness);
// DIR/best.xml read under `rules`; InputError naming the file.
Genome read_best_genome(const std::filesystem::path& dir, const GenomeRules& rules);
// DIR/best.txt's text, or nothing if there is none.
std::optional<std::string> read_best_text(const std::filesystem::path& dir);

// Writes DIR/hall_of_fame.xml (common/run/hall_of_fame.hpp) atomically.
void write_hall_of_fame(const std::filesystem::path& dir, const HallOfFame& hall);
// Reads a hall-of-fame file (DIR/hall_of_fame.xml, or a copy of it anywhere); InputError naming
// the file and line when it is missing, malformed or not a hall of fame.
HallOfFame read_hall_of_fame_file(const std::filesystem::path& path);

}  // namespace snakebot
