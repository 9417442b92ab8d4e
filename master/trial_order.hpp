// The order in which a generation's trials are handed to the workers: the longest predicted
// first, so that the last trials of a batch are short ones and workers finish together. Only the
// order of dispatch changes; results are mapped back to the jobs' order, so no result depends on
// it. The cost predictor uses only what the master knows before a trial runs.
#pragma once

#include <cstddef>
#include <vector>

#include "common/genome/genome.hpp"

namespace snakebot {

// A trial's predicted CPU time, ms of the development VM, from the genome's size alone: 123.1 -
// 3.07 ln(nodes of both trees), the least-squares fit to bench/data/trial-times.csv (larger trees
// move more and touch the floor less). Scene and terrain are left out: their measured means
// differ by less than the noise. Only the order it gives is used.
double predicted_trial_cost_ms(const Genome& g);
double predicted_trial_cost_ms(std::size_t nodes);

// A permutation of 0..cost.size()-1: the largest cost first, ties in index order (stable).
std::vector<std::size_t> longest_first(const std::vector<double>& cost);

}  // namespace snakebot
