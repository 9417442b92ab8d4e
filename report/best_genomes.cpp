#include "report/best_genomes.hpp"

#include <utility>

#include "common/genome/infix.hpp"
#include "common/run/best_files.hpp"
#include "report/eq1.hpp"
#include "report/gnuplot.hpp"

namespace snakebot::report {

namespace {

// The Eq. 1 parts of a genome's trees, e.g. "horizontal: 0.45 · sin(ID + time + 1.5), a term of
// the output", and whether any of them is such a term.
struct Eq1Parts {
  std::string text;  // "" if no tree has one
  bool as_term = false;
};

Eq1Parts eq1_parts(const Genome& g) {
  Eq1Parts out;
  for (const auto& [name, tree] :
       {std::pair("horizontal", &g.horizontal), std::pair("vertical", &g.vertical)}) {
    // The raw tree, or else its simplified form (constants folded, identities removed).
    auto m = find_eq1(*tree);
    if (!m || m->placement == Eq1Placement::Nested)
      if (auto simplified = find_eq1(simplify(*tree));
          simplified && (!m || simplified->placement == Eq1Placement::Term))
        m = simplified;
    if (!m) continue;
    const bool term = m->placement == Eq1Placement::Term;
    out.as_term = out.as_term || term;
    out.text += (out.text.empty() ? "" : "; ") + std::string(name) + ": " + fmt("%.4g", m->c1) +
                " · sin(ID + time + " + fmt("%.4g", m->c2) + ")" +
                (term ? ", a term of the output" : ", nested in another function");
  }
  return out;
}

// The approach's finished run with the highest best-of-run fitness (the first of equals); none
// without a finished run.
const RunFolder* best_finished_run(const ArmRuns& a) {
  const RunFolder* best = nullptr;
  for (const RunFolder& r : a.runs)
    if (r.finished() && (!best || r.summary->best_fitness > best->summary->best_fitness)) best = &r;
  return best;
}

// The best run's genome as a code block: its best.txt, else the supplied genome simplified.
std::string best_genome_block(const ArmRuns& a, const RunFolder& best,
                              const std::vector<BestOfRun>& genomes) {
  std::string infix = read_best_text(best.dir).value_or("");
  if (infix.empty()) {
    // No best.txt: print the supplied genome, simplified, if there is one.
    for (const BestOfRun& g : genomes)
      if (g.approach == a.name && g.run == best.index)
        infix = "horizontal: " + to_infix(simplify(g.genome.horizontal)) +
                "\nvertical: " + to_infix(simplify(g.genome.vertical)) + "\n";
  }
  if (infix.empty()) infix = "(no best.txt)\n";
  if (!infix.empty() && infix.back() != '\n') infix += '\n';
  return "```\n" + infix + "```\n\n";
}

// The Eq. 1 check of the approach's supplied genomes (of finished runs): the best run's parts,
// and how many runs (and successful runs) have one.
std::string eq1_check_markdown(const ArmRuns& a, const RunFolder& best,
                               const std::vector<BestOfRun>& genomes,
                               const ReportOptions& options) {
  int checked = 0, with_eq1 = 0, as_term = 0, successful = 0, successful_with_eq1 = 0;
  Eq1Parts best_eq1;
  bool best_checked = false;
  for (const BestOfRun& g : genomes) {
    if (g.approach != a.name) continue;
    const RunFolder* run = nullptr;
    for (const RunFolder& r : a.runs)
      if (r.index == g.run && r.finished()) run = &r;
    if (!run) continue;
    const Eq1Parts eq1 = eq1_parts(g.genome);
    ++checked;
    with_eq1 += eq1.text.empty() ? 0 : 1;
    as_term += eq1.as_term ? 1 : 0;
    if (run->summary->best_fitness > options.success_threshold) {
      ++successful;
      successful_with_eq1 += eq1.text.empty() ? 0 : 1;
    }
    if (run == &best) {
      best_checked = true;
      best_eq1 = eq1;
    }
  }
  if (checked == 0) return "Eq. 1 form: not checked (no genome read).\n\n";
  std::string md;
  if (best_checked && best_eq1.text.empty())
    md += "This genome has no part of the Eq. 1 form C1 · sin(ID + time + C2).\n\n";
  else if (best_checked)
    md += "This genome has a part of the Eq. 1 form: " + best_eq1.text + ".\n\n";
  md += "Genomes with an Eq. 1 part: " + std::to_string(with_eq1) + " of " +
        std::to_string(checked) + " finished runs (" + std::to_string(as_term) +
        " as a term of the output); " + std::to_string(successful_with_eq1) + " of " +
        std::to_string(successful) + " successful (fitness > " +
        fmt("%g", options.success_threshold) + ") runs.\n\n";
  return md;
}

}  // namespace

std::string best_genomes_markdown(const ExperimentFolder& ex, const std::vector<BestOfRun>& genomes,
                                  const ReportOptions& options) {
  std::string md;
  for (const ArmRuns& a : ex.arms) {
    md += "### " + a.name + "\n\n";
    const RunFolder* best = best_finished_run(a);
    if (!best) {
      md += "No finished run.\n\n";
      continue;
    }
    md += "Best finished run: " + run_folder_name(best->index) + ", fitness " +
          fmt("%.1f", best->summary->best_fitness) + " (`" +
          (best->dir / kBestGenomeFile).string() + "`).\n\n";
    md += best_genome_block(a, *best, genomes);
    // The Eq. 1 check needs the genomes themselves.
    md += eq1_check_markdown(a, *best, genomes, options);
  }
  return md;
}

}  // namespace snakebot::report
