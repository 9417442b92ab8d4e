// `snakebot seed`: writes the initial individuals of a seeded stage 2 (typical seeding or GT) as
// `evolve` builds them, through the same functions (read_seed_pool, initial_population), so a
// seeded population can be looked at (`show`) and evaluated (`eval`) without running evolution.
#include <climits>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"
#include "common/genome/genome_xml.hpp"
#include "master/run_config.hpp"
#include "master/seed_pool.hpp"
#include "master/seeding.hpp"

namespace snakebot::app {

namespace {

namespace fs = std::filesystem;

// The corridor stage, the one a pool seeds (stage numbers as in the run folder's stats.csv).
constexpr Stage kSeededStage = Stage::Sensing;

// Whether an existing --out file may be replaced.
enum class Overwrite : std::uint8_t { Refuse, Replace };

struct SeedArgs {
  std::string approach_name;  // "seeding" or "gt" (checked by the command line)
  std::string pool;
  int count = 0;
  std::string out;
  std::optional<std::uint64_t> seed;  // overrides run.seed, as evolve's --seed
  std::string config;
  bool force = false;
};

// The run config `evolve` would use: RUN.toml (or every default without --config) with --seed.
RunConfig seed_config(const SeedArgs& a) {
  const std::string seed = a.seed ? std::to_string(*a.seed) : std::string();
  if (!a.config.empty()) return load_run_config(a.config, {}, seed);
  toml::table table;
  if (a.seed) apply_override(table, "run.seed=" + seed);
  return read_run_config(table, "the default run config");
}

int run_seed(const SeedArgs& a) {
  const Approach approach = *approach_from_name(a.approach_name);
  const RunConfig config = seed_config(a);
  const std::size_t population = config.gp.population_size;
  if (a.count < 1 || static_cast<std::size_t>(a.count) > population)
    throw InputError("--count " + std::to_string(a.count) + " is out of range: it must be 1.." +
                     std::to_string(population) + " (gp.population_size of " +
                     (a.config.empty() ? std::string("the default config") : a.config) +
                     "); to build more, pass a --config with a larger gp.population_size");
  const fs::path out(a.out);
  const fs::path folder = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(folder))
    throw InputError("--out " + a.out + ": the folder " + folder.string() +
                     " does not exist; create it first");
  if (fs::is_directory(out))
    throw InputError("--out " + a.out + " is a folder; give a file name, e.g. " +
                     (out / "population.xml").string());
  const Overwrite overwrite = a.force ? Overwrite::Replace : Overwrite::Refuse;
  if (overwrite == Overwrite::Refuse && fs::exists(out))
    throw InputError("--out " + a.out + " exists; pass --force to overwrite it");

  const std::vector<Genome> pool = read_seed_pool(a.pool, config.gp);
  std::vector<Genome> individuals =
      initial_population(approach, pool, config.gp, Sensing::On, config.seed, kSeededStage);
  individuals.resize(static_cast<std::size_t>(a.count));
  const std::string xml = genomes_to_xml(individuals);
  if (overwrite == Overwrite::Replace)
    write_file_atomically(a.out, xml);
  else if (write_file_if_absent(a.out, xml) == PublishOutcome::AlreadyThere)
    throw InputError("--out " + a.out + " exists; pass --force to overwrite it");

  // initial_population copies the pool (already cut to gp.pool_size) to the first indices.
  const std::size_t copies = std::min(pool.size(), population);
  const std::size_t shown_copies = std::min(copies, individuals.size());
  // Individuals are numbered from 0, as in the file (`show --genome K`).
  const auto indices = [](std::size_t from, std::size_t to) {
    return to == from + 1 ? std::to_string(from)
                          : std::to_string(from) + ".." + std::to_string(to - 1);
  };
  std::string parts;
  if (shown_copies > 0)
    parts = indices(0, shown_copies) +
            (shown_copies == 1 ? " the pool's genome" : " the pool's genomes") + " unchanged";
  if (individuals.size() > shown_copies)
    parts += (parts.empty() ? "" : ", ") + indices(shown_copies, individuals.size()) + " " +
             (approach == Approach::Gt ? "built by GT, C(A, B)" : "random");
  std::printf("seed: %s: %zu of the %zu stage-2 initial individuals of run seed %llu (%s): %s\n",
              a.out.c_str(), individuals.size(), population,
              static_cast<unsigned long long>(config.seed), a.approach_name.c_str(), parts.c_str());
  return 0;
}

}  // namespace

void add_seed_command(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<SeedArgs>();
  CLI::App* cmd = app.add_subcommand(
      "seed",
      "Write the stage-2 initial individuals that evolve builds from a pool (typical seeding or "
      "GT), as a <genomes> pool file");
  cmd->add_option("--approach", args->approach_name,
                  "seeding (pool + random) or gt (pool + C(A, B))")
      ->required()
      ->check(CLI::IsMember({"seeding", "gt"}));
  cmd->add_option("--pool", args->pool,
                  "Pool file (<genomes> XML, best first, e.g. a run's pool.xml); its first "
                  "gp.pool_size genomes seed stage 2, as in evolve --seed-pool")
      ->required();
  cmd->add_option("--count", args->count,
                  "How many individuals to write: the first N of the stage-2 population "
                  "(1..gp.population_size)")
      ->required();
  cmd->add_option("--out", args->out,
                  "Population file to write (<genomes> XML); an existing file is refused unless "
                  "--force")
      ->required();
  cmd->add_option("--seed", args->seed, "Run seed (overrides run.seed of --config; default 1)")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{INT64_MAX}));
  cmd->add_option("--config", args->config,
                  "Run configuration (TOML) whose [gp] and [run] seed are used; without it, "
                  "evolve's defaults");
  cmd->add_flag("--force", args->force, "Overwrite --out if it exists");
  cmd->callback([&run, args] { run = [args] { return run_seed(*args); }; });
}

}  // namespace snakebot::app
