// The genome files `snakebot show` and `snakebot eval` read: a <genome> document, a <genomes> pool
// or population, or a run's hall of fame (hall_of_fame.xml), and `--genome K`, which picks one of
// their genomes (numbered from 0 in file order, as every pool's).
#pragma once

#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/genome/genome_rules.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/run/hall_of_fame.hpp"

namespace snakebot::app {

enum class GenomeFileKind : std::uint8_t { Genome, Pool, HallOfFame };

struct GenomeFile {
  std::string path;
  GenomeFileKind kind = GenomeFileKind::Genome;
  std::vector<GenomeRecord> records;  // in file order (a hall's: genome and recorded fitness)
  std::optional<HallOfFame> hall;     // kind HallOfFame: entries[i] is records[i]'s
};

// Reads `path` of any of the three kinds: genomes and pools under `rules`, a hall of fame as
// common/run/run_folder.hpp reads it. InputError naming the file and line; for a run or experiment
// folder, or a TOML config, given instead, saying what to give: `run_does` is what the command's
// --run DIR does ("" for a command without --run and --config).
GenomeFile read_genome_input(const std::string& path, const GenomeRules& rules,
                             const std::string& run_does = "");

// --genome K, added to `cmd`: which genome of the file (`help` says what the command takes
// without it).
struct GenomeChoice {
  std::size_t index = 0;
  CLI::Option* option = nullptr;
};
void add_genome_option(CLI::App& cmd, GenomeChoice& choice, const std::string& help);

// The indices of `file`'s genomes `choice` selects: all, or K alone. InputError "--genome K: FILE
// holds genomes 0..N-1" when K is out of range.
std::vector<std::size_t> chosen_genomes(const GenomeFile& file, const GenomeChoice& choice);

// What the hall of fame records of its entry `i`: "stage 2 rank 0 (0..9), fitness F, generation
// G, index I, in the corridor (rough terrain, map seed M), trial seed S" (seeds listed).
std::string hall_entry_text(const HallOfFame& hall, std::size_t i);

// A line on a hall that began after its run (HallOfFame::begins), or "" for a whole one.
std::string hall_begins_note(const HallOfFame& hall);

}  // namespace snakebot::app
