// Random streams. Every stream is derived from (run seed, stage, generation, index, purpose), never
// from a rank or the order in which results arrive, so a run is the same on any number of ranks.
// The engine and the distributions are ours, so a stream is the same with any standard library.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

namespace snakebot {

// What a stream is used for: two purposes with the same coordinates get independent streams.
enum class StreamPurpose : std::uint64_t {
  Initialisation = 1,
  Selection = 2,
  Variation = 3,
  Seeding = 4,
  TrialSeeds = 5,
  MapSeed = 6,
  Experiment = 7,
  RunMap = 8,                 // a run's rough-terrain map (fitness.map = "run")
  GenerationMap = 9,          // a generation's map (fitness.map = "generation")
  GenerationTrialSeeds = 10,  // a generation's trial seeds (fitness.trial_seeds = "generation")
  PoolTrials = 11,            // the trials that re-run stage 1's pool candidates
  Test = 99,
};

// SplitMix64 finaliser: a bijective 64-bit mix.
std::uint64_t mix64(std::uint64_t x);

// xoshiro256** (Blackman & Vigna): fast, 256-bit state, a UniformRandomBitGenerator.
class Rng {
 public:
  using result_type = std::uint64_t;
  explicit Rng(std::uint64_t seed = 0);
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  result_type operator()();
  const std::array<std::uint64_t, 4>& state() const { return s_; }
  bool operator==(const Rng&) const = default;

 private:
  std::array<std::uint64_t, 4> s_{};
};

// The stream for (seed, stage, generation, index, purpose).
Rng derive_rng(std::uint64_t seed, std::uint32_t stage, std::uint32_t generation,
               std::uint64_t index, StreamPurpose purpose);

// A 64-bit value derived from the same coordinates (e.g. a trial seed or a child run's seed).
std::uint64_t derive_seed(std::uint64_t seed, std::uint32_t stage, std::uint32_t generation,
                          std::uint64_t index, StreamPurpose purpose);

// Uniform in [0, 1), 53 bits.
double uniform01(Rng& rng);
// Uniform in [lo, hi).
double uniform(Rng& rng, double lo, double hi);
// Uniform integer in [0, n); n > 0. Unbiased (Lemire's method).
std::uint64_t uniform_index(Rng& rng, std::uint64_t n);
// True with probability p.
bool bernoulli(Rng& rng, double p);

}  // namespace snakebot
