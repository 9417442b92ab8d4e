#include "master/trial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace snakebot {

double predicted_trial_cost_ms(std::size_t nodes) {
  return 123.06 - 3.07 * std::log(static_cast<double>(std::max<std::size_t>(nodes, 1)));
}

double predicted_trial_cost_ms(const Genome& g) {
  return predicted_trial_cost_ms(g.horizontal.size() + g.vertical.size());
}

std::vector<std::size_t> longest_first(const std::vector<double>& cost) {
  std::vector<std::size_t> order(cost.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

}  // namespace snakebot
