#include "app/genome_input.hpp"

#include <filesystem>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/base/text_file.hpp"
#include "common/run/best_files.hpp"
#include "common/run/experiment_folder.hpp"
#include "common/run/run_folder.hpp"

namespace snakebot::app {

namespace {

namespace fs = std::filesystem;

// A folder given where a genome file is expected: a run's or an experiment's says what to give.
void check_not_a_folder(const std::string& path, const std::string& run_does) {
  if (!fs::is_directory(path)) return;
  const fs::path dir(path);
  if (is_run_folder(dir)) {
    std::string files;
    for (const char* f : {kBestGenomeFile, kHallOfFameFile, kPoolFile})
      if (fs::exists(dir / f)) files += (files.empty() ? "" : ", ") + (dir / f).string();
    std::string what = path + " is a run folder, not a genome file";
    if (!run_does.empty()) what += ": --run " + path + " " + run_does;
    if (!files.empty())
      what +=
          (run_does.empty() ? ": give one of its files, " : "; or give one of its files, ") + files;
    throw InputError(what);
  }
  if (is_experiment_folder(dir)) {
    const std::vector<RunFolderPlace> runs = list_run_folders(dir);
    std::string what = path + " is an experiment folder, not a genome file: give one of its runs";
    if (!runs.empty())
      what += ", e.g. " + (run_does.empty() ? (runs.front().dir / kBestGenomeFile).string()
                                            : "--run " + runs.front().dir.string());
    throw InputError(what);
  }
  throw InputError(path + " is a folder, not a genome file");
}

// A TOML file (a config) given where a genome file is expected.
void check_not_toml(const std::string& text, const std::string& path, const std::string& run_does) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] == '<') return;
  try {
    if (parse_toml_text(text, path).empty()) return;
  } catch (const InputError&) {
    return;  // not TOML either: the XML reader says what is wrong
  }
  throw InputError(path +
                   " is TOML (a config), not a genome file: give a genome (<genome> XML), a pool "
                   "(<genomes>) or a run's hall_of_fame.xml" +
                   (run_does.empty() ? std::string() : "; a config goes with --config"));
}

}  // namespace

GenomeFile read_genome_input(const std::string& path, const GenomeRules& rules,
                             const std::string& run_does) {
  GenomeFile f;
  f.path = path;
  check_not_a_folder(path, run_does);
  const std::string text = read_text_file(path);
  check_not_toml(text, path, run_does);
  if (is_hall_of_fame_document(text)) {
    f.kind = GenomeFileKind::HallOfFame;
    f.hall = read_hall_of_fame_file(path);
    for (const HallOfFameEntry& e : f.hall->entries)
      f.records.push_back(GenomeRecord{e.genome, e.fitness, {}, std::nullopt});
    return f;
  }
  GenomeDocument doc = genome_document_from_xml(text, path, rules);
  f.kind = doc.kind == GenomeDocumentKind::Pool ? GenomeFileKind::Pool : GenomeFileKind::Genome;
  f.records = std::move(doc.records);
  return f;
}

void add_genome_option(CLI::App& cmd, GenomeChoice& choice, const std::string& help) {
  // No default shown: without the option the command takes every genome of the file (or its
  // only one), not genome 0; `help` says which.
  choice.option = cmd.add_option("--genome", choice.index, help)->default_str("");
}

std::vector<std::size_t> chosen_genomes(const GenomeFile& file, const GenomeChoice& choice) {
  const std::size_t n = file.records.size();
  if (choice.option == nullptr || choice.option->count() == 0) {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i)
      all[i] = i;
    return all;
  }
  if (n == 0)
    throw InputError("--genome " + std::to_string(choice.index) + ": " + file.path +
                     " holds no genome");
  if (choice.index >= n)
    throw InputError(
        "--genome " + std::to_string(choice.index) + ": " + file.path + " holds " +
        (n == 1 ? "one genome, 0" : std::to_string(n) + " genomes, 0.." + std::to_string(n - 1)) +
        "; give one of them");
  return {choice.index};
}

std::string hall_entry_text(const HallOfFame& hall, std::size_t i) {
  const HallOfFameEntry& e = hall.entries[i];
  const std::size_t in_stage = hall.of_stage(e.stage).size();
  std::string seeds;
  for (const std::uint64_t s : e.trial_seeds) {
    if (!seeds.empty()) seeds += ", ";
    seeds += std::to_string(s);
  }
  return "stage " + std::to_string(stage_number(e.stage)) + " rank " +
         std::to_string(hall.rank(i)) + " (0.." + std::to_string(in_stage - 1) + "), fitness " +
         format_double(e.fitness) + ", generation " + std::to_string(e.generation) + ", index " +
         std::to_string(e.index) + ", " + scene_text(e.scene) + ", trial seed" +
         (e.trial_seeds.size() == 1 ? " " : "s ") + seeds;
}

std::string hall_begins_note(const HallOfFame& hall) {
  if (!hall.begins) return "";
  return "the hall of fame begins at stage " + std::to_string(stage_number(hall.begins->stage)) +
         " generation " + std::to_string(hall.begins->generation) +
         ": its run was resumed there from a checkpoint of a snakebot without a hall of fame, and "
         "earlier generations are not in it";
}

}  // namespace snakebot::app
