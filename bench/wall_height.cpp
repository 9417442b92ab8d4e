// How high the Snakebot's segments rise in the rough corridor, to choose the height of walls and
// tall boxes (docs/manual.md "Scenes"): every genome of configs/genomes/*.xml ("shipped"), every
// best.xml under results/ ("committed best") and N random genomes of the GP's own initialisation
// (initial_individual, sensing on, stage 2: "random"), each over trial seeds 0..T-1 on map seed 1,
// with the configured wall height and lid (defaults: the shipped ones). Peak height = the highest
// top (centre z + radius) of any sphere over the trial, at every physics sub-step
// (TrialResult::peak_height_m). Prints, per group and overall, the trials by status and the
// maximum, 99th percentile and median of the peak height, whether the highest stays within 80% of
// the wall height, and the smallest wall height for which it would. A best.xml that this snakebot
// refuses to read is listed with the reason and left out.
//   wall_height [--root DIR] [--config FILE] [--wall-height M] [--lid open|closed] [--random N]
//               [--trials T] [--map-seed N] [--random-seed S] [--csv FILE]
// Exit code 2 on a bad option, config or genome (the message names it).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/trial/sim_def.hpp"
#include "master/gp_def.hpp"
#include "master/initialisation.hpp"
#include "worker/ode_handles.hpp"
#include "worker/trial.hpp"

namespace {

using namespace snakebot;
namespace fs = std::filesystem;

struct Options {
  std::string root = ".";
  std::string config_path;
  double wall_height_m = -1;  // < 0: the config's (or the default)
  std::string lid;            // empty: the config's (or the default)
  int random_count = 200;
  int trials = 5;
  std::uint64_t map_seed = 1;
  std::uint64_t random_seed = 1;
  std::string csv_path;
};

struct NamedGenome {
  std::string group, name;
  Genome genome;
};

struct TrialRow {
  std::size_t genome;  // index into the genome list
  std::uint64_t trial_seed;
  TrialResult result;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::fprintf(stderr,
               "wall_height: %s\nusage: wall_height [--root DIR] [--config FILE] [--wall-height M] "
               "[--lid open|closed] [--random N] [--trials T] [--map-seed N] [--random-seed S] "
               "[--csv FILE]\n",
               what.c_str());
  std::exit(2);
}

template <class T>
T number_option(const std::string& key, const std::string& text, T lo, T hi) {
  const std::optional<T> v = parse_number<T>(text);
  if (!v || *v < lo || *v > hi)
    usage_error(key + " must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                "], not \"" + text + "\"");
  return *v;
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i];
    if (i + 1 >= argc) usage_error(key + " needs a value");
    const std::string v = argv[i + 1];
    if (key == "--root")
      o.root = v;
    else if (key == "--config")
      o.config_path = v;
    else if (key == "--wall-height")
      o.wall_height_m = number_option<double>(key, v, 0.01, 10.0);
    else if (key == "--lid") {
      if (v != "open" && v != "closed")
        usage_error("--lid must be open or closed, not \"" + v + "\"");
      o.lid = v;
    } else if (key == "--random")
      o.random_count = number_option<int>(key, v, 0, 100000);
    else if (key == "--trials")
      o.trials = number_option<int>(key, v, 1, 10000);
    else if (key == "--map-seed")
      o.map_seed = number_option<std::uint64_t>(key, v, 0, UINT64_MAX);
    else if (key == "--random-seed")
      o.random_seed = number_option<std::uint64_t>(key, v, 0, UINT64_MAX);
    else if (key == "--csv")
      o.csv_path = v;
    else
      usage_error("unknown option \"" + key + "\"");
  }
  return o;
}

// Any valid genome, sensing on, generous limits (GT's genomes may exceed the default limits).
GenomeRules any_genome() {
  GenomeRules rules{Sensing::On, TreeLimits{}};
  rules.limits.max_depth = 1000;
  rules.limits.max_size = 1000000;
  return rules;
}

std::vector<fs::path> sorted_files(const fs::path& dir, bool recursive, const std::string& name,
                                   const std::string& extension) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  const auto take = [&](const fs::directory_entry& e) {
    if (!e.is_regular_file()) return;
    if (!name.empty() && e.path().filename() != name) return;
    if (!extension.empty() && e.path().extension() != extension) return;
    out.push_back(e.path());
  };
  if (recursive)
    for (const auto& e : fs::recursive_directory_iterator(dir))
      take(e);
  else
    for (const auto& e : fs::directory_iterator(dir))
      take(e);
  std::sort(out.begin(), out.end());
  return out;
}

// Nearest-rank percentile q (0..1] of sorted values.
double percentile(const std::vector<double>& sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::max<std::size_t>(rank, 1) - 1];
}

void print_group(const std::string& label, std::size_t genomes, const std::vector<TrialRow>& rows,
                 const std::vector<NamedGenome>& all, double wall_m) {
  std::vector<double> peaks;
  int ok = 0, unstable = 0, escaped = 0, error = 0;
  const TrialRow* highest = nullptr;
  for (const TrialRow& r : rows) {
    if (label != "all" && all[r.genome].group != label) continue;
    peaks.push_back(r.result.peak_height_m);
    ok += r.result.status == TrialStatus::Ok;
    unstable += r.result.status == TrialStatus::Unstable;
    escaped += r.result.status == TrialStatus::Escaped;
    error += r.result.status == TrialStatus::Error;
    if (highest == nullptr || r.result.peak_height_m > highest->result.peak_height_m) highest = &r;
  }
  if (peaks.empty()) {
    std::printf("%-15s %7zu %6d   (no trials)\n", label.c_str(), genomes, 0);
    return;
  }
  std::sort(peaks.begin(), peaks.end());
  std::printf("%-15s %7zu %6zu %5d %8d %7d %5d %8.3f %8.3f %8.3f %7.0f%%  %s seed %llu\n",
              label.c_str(), genomes, peaks.size(), ok, unstable, escaped, error, peaks.back(),
              percentile(peaks, 0.99), percentile(peaks, 0.5), 100.0 * peaks.back() / wall_m,
              all[highest->genome].name.c_str(),
              static_cast<unsigned long long>(highest->trial_seed));
}

int run(const Options& o) {
  SimDef def = default_sim_def();
  if (!o.config_path.empty()) {
    const toml::table table = parse_toml_file(o.config_path);
    TableReader root(table, o.config_path);
    def = read_sim_def(root);
  }
  if (o.wall_height_m > 0) def.scene.wall_height_m = o.wall_height_m;
  if (!o.lid.empty()) def.scene.lid = o.lid == "open" ? CorridorLid::Open : CorridorLid::Closed;

  std::vector<NamedGenome> genomes;
  const fs::path root(o.root);
  std::size_t shipped = 0, best = 0;
  for (const fs::path& f : sorted_files(root / "configs" / "genomes", false, "", ".xml")) {
    const auto records = read_genome_records_file(f.string(), any_genome());
    for (std::size_t i = 0; i < records.size(); ++i) {
      // A pool's genomes are named FILE#INDEX (appended, not "#" + ...: GCC 12 -Wrestrict).
      std::string label = fs::relative(f, root).string();
      if (records.size() > 1) label.append("#").append(std::to_string(i));
      genomes.push_back({"shipped", label, records[i].genome});
      ++shipped;
    }
  }
  // A best.xml this snakebot refuses (e.g. a version-1 genome that reads the LRF) cannot be run:
  // it is listed, not measured. A shipped genome must be readable.
  std::vector<std::pair<std::string, std::string>> refused;  // file, reason
  for (const fs::path& f : sorted_files(root / "results", true, "best.xml", "")) {
    try {
      genomes.push_back({"committed best", fs::relative(f, root).string(),
                         read_genome_file(f.string(), any_genome())});
      ++best;
    } catch (const InputError& e) {
      refused.emplace_back(fs::relative(f, root).string(), e.what());
    }
  }
  if (shipped == 0) usage_error("no genome under " + (root / "configs" / "genomes").string());
  const GpDef gp;
  for (int i = 0; i < o.random_count; ++i)
    genomes.push_back({"random", std::string("random #").append(std::to_string(i)),
                       initial_individual(gp, Sensing::On, o.random_seed, Stage::Sensing,
                                          static_cast<std::size_t>(i))});

  ensure_ode_initialised();
  TrialRunner runner(def);
  const SceneSpec scene{SceneKind::Corridor, Terrain::Rough, o.map_seed};
  std::vector<TrialRow> rows;
  for (std::size_t g = 0; g < genomes.size(); ++g)
    for (int k = 0; k < o.trials; ++k) {
      const auto seed = static_cast<std::uint64_t>(k);
      rows.push_back({g, seed, runner.run(genomes[g].genome, TrialSpec{scene, seed})});
    }

  const double wall = def.scene.wall_height_m;
  std::printf(
      "wall_height: rough corridor, map seed %llu, trial seeds 0..%d, wall height %.3f m, lid %s, "
      "random genomes from seed %llu\n",
      static_cast<unsigned long long>(o.map_seed), o.trials - 1, wall,
      def.scene.lid == CorridorLid::Open ? "open" : "closed",
      static_cast<unsigned long long>(o.random_seed));
  std::printf("peak height = highest top (centre z + radius) of any sphere over the trial, m\n");
  std::printf("%-15s %7s %6s %5s %8s %7s %5s %8s %8s %8s %8s  %s\n", "group", "genomes", "trials",
              "ok", "unstable", "escaped", "error", "max", "p99", "median", "max/wall",
              "highest trial");
  const std::size_t random = static_cast<std::size_t>(o.random_count);
  print_group("shipped", shipped, rows, genomes, wall);
  print_group("committed best", best, rows, genomes, wall);
  print_group("random", random, rows, genomes, wall);
  print_group("all", genomes.size(), rows, genomes, wall);

  double top = 0;
  bool escaped = false;
  for (const TrialRow& r : rows) {
    top = std::max(top, r.result.peak_height_m);
    escaped = escaped || r.result.status == TrialStatus::Escaped;
  }
  if (!refused.empty()) {
    // The reason is often the same for all: given in full once, then the files.
    std::printf(
        "%zu committed best genome(s) refused by this snakebot, not measured; the first: %s\n",
        refused.size(), refused.front().second.c_str());
    for (const auto& [file, why] : refused)
      std::printf("  %s\n", file.c_str());
  }
  const bool met = top <= 0.8 * wall && !escaped;
  std::printf(
      "highest peak %.3f m = %.0f%% of the wall height %.3f m: %s (criterion: <= 80%%, no "
      "trial escaped); walls of at least %.3f m meet it\n",
      top, 100.0 * top / wall, wall, met ? "criterion met" : "criterion NOT met", top / 0.8);

  if (!o.csv_path.empty()) {
    std::ofstream csv(o.csv_path);
    csv << "group,genome,trial_seed,status,fitness,peak_height_m\n";
    char line[64];
    for (const TrialRow& r : rows) {
      std::snprintf(line, sizeof line, ",%.6f,%.6f\n", r.result.fitness, r.result.peak_height_m);
      csv << genomes[r.genome].group << ',' << genomes[r.genome].name << ',' << r.trial_seed << ','
          << name(r.result.status) << line;
    }
    if (!csv) {
      std::fprintf(stderr, "wall_height: cannot write %s\n", o.csv_path.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  try {
    return run(o);
  } catch (const InputError& e) {
    std::fprintf(stderr, "wall_height: %s\n", e.what());
    return 2;
  }
}
