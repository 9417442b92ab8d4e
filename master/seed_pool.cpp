#include "master/seed_pool.hpp"

#include "common/base/errors.hpp"
#include "common/genome/genome_xml.hpp"
#include "master/seeding.hpp"

namespace snakebot {

std::vector<Genome> read_seed_pool(const std::string& path, const GpDef& gp) {
  // A <genomes> pool, or a single <genome>: a pool of one.
  std::vector<Genome> pool;
  for (GenomeRecord& r : read_genome_records_file(path, GenomeRules{Sensing::On, gp.limits}))
    pool.push_back(std::move(r.genome));
  if (pool.empty()) throw InputError(path + ": the pool holds no genome");
  return first_distinct(pool, gp.pool_size);
}

}  // namespace snakebot
