// Selection: binary tournament and elitism. Fitness is maximised.
#pragma once

#include <cstddef>
#include <vector>

#include "common/base/random.hpp"

namespace snakebot {

// Index of the winner of a tournament of `size` individuals drawn uniformly with replacement;
// ties go to the lower index, so the result depends only on the stream.
std::size_t tournament(const std::vector<double>& fitness, std::size_t size, Rng& rng);

// Indices of the `count` fittest individuals, best first; ties broken by the lower index.
std::vector<std::size_t> elite_indices(const std::vector<double>& fitness, std::size_t count);

}  // namespace snakebot
