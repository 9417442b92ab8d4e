// How a genome's N trials become its fitness: each trial's score (an error or a non-finite
// fitness counts 0), combined by [fitness] aggregate of a run config. One definition, used by the
// evolution (master/evaluation.hpp) and by whatever re-runs a genome's trials to check a recorded
// fitness (`snakebot eval`, `eval --run`, `replay --run`, the report), so all give the same bits.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "common/base/name_table.hpp"
#include "common/trial/trial_result.hpp"

namespace snakebot {

enum class FitnessAggregate : std::uint8_t { Mean, Median, Minimum };

inline constexpr NameTable<FitnessAggregate, 3> kFitnessAggregateNames = {
    {{"mean", FitnessAggregate::Mean},
     {"median", FitnessAggregate::Median},
     {"min", FitnessAggregate::Minimum}}};

std::string_view aggregate_name(FitnessAggregate a);  // "mean", "median", "min"
std::optional<FitnessAggregate> aggregate_from_name(std::string_view name);

// The aggregate of `fitness` (in trial order: the mean sums in that order). 0 for no value.
double aggregate_fitness(std::vector<double> fitness, FitnessAggregate how);

// What one trial scores: its fitness, or 0 when it ended in an error or its fitness is not
// finite.
double trial_score(const TrialResult& result);

// The fitness of a genome with these trial results (in trial order): their trial_score()s
// combined by `how`.
double genome_fitness(const std::vector<TrialResult>& results, FitnessAggregate how);

}  // namespace snakebot
