#include "master/selection.hpp"

#include <algorithm>
#include <numeric>

namespace snakebot {

std::size_t tournament(const std::vector<double>& fitness, std::size_t size, Rng& rng) {
  std::size_t best = uniform_index(rng, fitness.size());
  for (std::size_t k = 1; k < size; ++k) {
    const std::size_t other = uniform_index(rng, fitness.size());
    if (fitness[other] > fitness[best] || (fitness[other] == fitness[best] && other < best))
      best = other;
  }
  return best;
}

std::vector<std::size_t> elite_indices(const std::vector<double>& fitness, std::size_t count) {
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  count = std::min(count, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count), order.end(),
                    [&](std::size_t a, std::size_t b) {
                      return fitness[a] > fitness[b] || (fitness[a] == fitness[b] && a < b);
                    });
  order.resize(count);
  return order;
}

}  // namespace snakebot
