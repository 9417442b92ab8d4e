// The pool file a run seeds its stage 2 from (run.seed_pool, `evolve --seed-pool`), read the one
// way `evolve` and `snakebot seed` both use.
#pragma once

#include <string>
#include <vector>

#include "common/genome/genome.hpp"
#include "common/genome/genome_xml.hpp"
#include "master/gp_def.hpp"

namespace snakebot {

// The pool stage 2 starts from: the file's genomes in file order (a <genomes> document, or a
// <genome> document as a pool of one; sensing on, each tree within gp.max_depth / gp.max_size),
// the first gp.pool_size distinct ones (a copy of an earlier genome is skipped; fewer when the
// file holds fewer). InputError naming the file (and line) for an unreadable or invalid file, or
// one that holds no genome.
std::vector<Genome> read_seed_pool(const std::string& path, const GpDef& gp);

// The same pool as records: each genome with the fitness, recorded fitness and label the file
// gives it (what a run seeded from the file copies into its own pool.xml).
std::vector<GenomeRecord> read_seed_pool_records(const std::string& path, const GpDef& gp);

}  // namespace snakebot
