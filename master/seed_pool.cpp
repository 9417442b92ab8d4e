#include "master/seed_pool.hpp"

#include <algorithm>

#include "common/base/errors.hpp"
#include "common/genome/genome_xml.hpp"
#include "master/seeding.hpp"

namespace snakebot {

std::vector<GenomeRecord> read_seed_pool_records(const std::string& path, const GpDef& gp) {
  // A <genomes> pool, or a single <genome>: a pool of one.
  std::vector<GenomeRecord> records =
      read_genome_records_file(path, GenomeRules{Sensing::On, gp.limits});
  if (records.empty()) throw InputError(path + ": the pool holds no genome");
  std::vector<Genome> genomes;
  for (const GenomeRecord& r : records)
    genomes.push_back(r.genome);
  // first_distinct keeps the first of equal genomes, in file order: so do these records.
  std::vector<GenomeRecord> pool;
  for (const Genome& g : first_distinct(genomes, gp.pool_size))
    pool.push_back(*std::find_if(records.begin(), records.end(),
                                 [&](const GenomeRecord& r) { return r.genome == g; }));
  return pool;
}

std::vector<Genome> read_seed_pool(const std::string& path, const GpDef& gp) {
  std::vector<Genome> pool;
  for (GenomeRecord& r : read_seed_pool_records(path, gp))
    pool.push_back(std::move(r.genome));
  return pool;
}

}  // namespace snakebot
