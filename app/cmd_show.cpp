// `snakebot show`: the genomes of a genome file, a pool or a run's hall of fame, readably: the
// decoded LRF and both trees in infix, with what the file records of each (docs/manual.md
// "`snakebot show`").
#include <cstdio>
#include <numbers>
#include <string>

#include "app/commands.hpp"
#include "app/genome_input.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/genome/infix.hpp"

namespace snakebot::app {

namespace {

// How `show` prints the trees: for reading (negligible constants as 0), simplify()'s exact
// form, or as stored.
enum class TreeView : std::uint8_t { Reading, Exact, Raw };

void print_tree(const char* name, const Tree& stored, const Tree& shown) {
  std::printf("%s tree (%zu %s, depth %d):\n  %s\n", name, stored.size(),
              stored.size() == 1 ? "node" : "nodes", stored.depth(), to_infix(shown).c_str());
}

void print_record(const GenomeRecord& r, TreeView view) {
  const Genome& g = r.genome;
  const LrfParams p = decode(g.lrf);
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  std::printf("LRF chromosome:\n");
  std::printf("  orientation %3u -> %.6g rad (%.6g deg)\n",
              static_cast<unsigned>(g.lrf[LrfAllele::Orientation]), p.orientation_rad,
              p.orientation_rad * kDegPerRad);
  std::printf("  range       %3u -> %.6g cm\n", static_cast<unsigned>(g.lrf[LrfAllele::Range]),
              p.range_cm);
  std::printf("  threshold   %3u -> %.6g rad (%.6g deg)\n",
              static_cast<unsigned>(g.lrf[LrfAllele::Threshold]), p.threshold_rad,
              p.threshold_rad * kDegPerRad);
  if (view == TreeView::Raw) {
    print_tree("horizontal", g.horizontal, g.horizontal);
    print_tree("vertical", g.vertical, g.vertical);
    return;
  }
  // The vertical tree's ADF is the horizontal tree's value: its bound lets x*0 and x-x fold.
  const double adf_bound = magnitude_bound(g.horizontal);
  if (view == TreeView::Exact) {
    print_tree("horizontal", g.horizontal, simplify(g.horizontal));
    print_tree("vertical", g.vertical, simplify(g.vertical, adf_bound));
    return;
  }
  print_tree("horizontal", g.horizontal, simplify_for_reading(g.horizontal));
  print_tree("vertical", g.vertical, simplify_for_reading(g.vertical, adf_bound));
}

}  // namespace

void add_show_command(CLI::App& app, CommandRun& run) {
  CLI::App* cmd = app.add_subcommand(
      "show",
      "Print a genome (or every genome of a <genomes> pool or a run's hall_of_fame.xml): its "
      "trees as infix, its decoded LRF parameters, and what the file records of it");
  auto path = std::make_shared<std::string>();
  auto raw = std::make_shared<bool>(false);
  auto exact = std::make_shared<bool>(false);
  auto choice = std::make_shared<GenomeChoice>();
  cmd->add_option("GENOME", *path, "genome, pool or hall-of-fame XML file")->required();
  CLI::Option* raw_flag = cmd->add_flag("--raw", *raw, "print the trees as stored, not simplified");
  cmd->add_flag("--exact", *exact,
                "simplify to the same value bit for bit (keeps constants below 1e-12, which the "
                "default shows as 0)")
      ->excludes(raw_flag);
  add_genome_option(
      *cmd, *choice,
      "print only genome K of the file (from 0, in file order; default: every genome)");
  cmd->callback([&run, path, raw, exact, choice] {
    run = [path, raw, exact, choice] {
      const TreeView view = *raw ? TreeView::Raw : *exact ? TreeView::Exact : TreeView::Reading;
      const GenomeFile file = read_genome_input(*path, GenomeRules{});
      const std::vector<std::size_t> chosen = chosen_genomes(file, *choice);
      if (file.hall && file.hall->begins)
        std::printf("%s: %s\n\n", path->c_str(), hall_begins_note(*file.hall).c_str());
      for (std::size_t k = 0; k < chosen.size(); ++k) {
        const std::size_t i = chosen[k];
        const GenomeRecord& r = file.records[i];
        if (k > 0) std::printf("\n");
        std::printf("genome %zu (0..%zu) in %s", i, file.records.size() - 1, path->c_str());
        if (file.hall) {
          std::printf(": %s", hall_entry_text(*file.hall, i).c_str());
        } else {
          if (!r.label.empty()) std::printf(", label \"%s\"", r.label.c_str());
          if (r.fitness) std::printf(", fitness %s", format_double(*r.fitness).c_str());
        }
        std::printf("\n");
        print_record(r, view);
      }
      if (file.records.empty()) std::printf("%s holds no genome\n", path->c_str());
      return 0;
    };
  });
}

}  // namespace snakebot::app
