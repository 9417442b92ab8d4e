#include "app/genome_input.hpp"

#include "common/errors.hpp"
#include "common/parse_number.hpp"
#include "common/run_folder.hpp"
#include "common/text_file.hpp"

namespace snakebot::app {

GenomeFile read_genome_input(const std::string& path, const GenomeRules& rules) {
  GenomeFile f;
  f.path = path;
  const std::string text = read_text_file(path);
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
  // No default shown: without the option every genome of the file is taken, not genome 0.
  choice.option =
      cmd.add_option("--genome", choice.index, help + " (default: every genome)")->default_str("");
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
