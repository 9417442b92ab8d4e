// The two stages of incremental evolution (the paper's Section "Incremental GP"): first the
// sensorless gait on the plain, then locomotion with sensing in the corridor. Canonical GP runs
// only the second. Files (checkpoint, summary.json, stats.csv) and random streams keep the
// numbers 1 and 2.
#pragma once

#include <cstdint>
#include <optional>

#include "common/genome/genome.hpp"

namespace snakebot {

enum class Stage : std::uint8_t {
  Locomotion = 1,  // stage 1: sensorless, on the plain
  Sensing = 2,     // stage 2: with the LRF, in the corridor (the only stage of canonical GP)
};

// 1 or 2: the number in files, logs and random-stream derivation.
constexpr std::uint32_t stage_number(Stage s) {
  return static_cast<std::uint32_t>(s);
}

// The stage numbered n (1 or 2), nothing for any other number.
constexpr std::optional<Stage> stage_from_number(std::uint64_t n) {
  if (n == 1) return Stage::Locomotion;
  if (n == 2) return Stage::Sensing;
  return std::nullopt;
}

// Whether genomes of the stage read the LRF: off in stage 1, on in stage 2.
constexpr Sensing stage_sensing(Stage s) {
  return s == Stage::Locomotion ? Sensing::Off : Sensing::On;
}

}  // namespace snakebot
