#include "common/base/random.hpp"

namespace snakebot {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Rng::Rng(std::uint64_t seed) {
  // Fill the state from a SplitMix64 sequence, as the xoshiro authors recommend.
  std::uint64_t z = seed;
  for (auto& word : s_) {
    word = mix64(z);  // mix64 adds the golden-ratio increment itself
    z += 0x9e3779b97f4a7c15ULL;
  }
}

// __extension__: 128-bit products are a GCC/Clang extension that -Wpedantic would flag.
__extension__ typedef unsigned __int128 Uint128;

static inline std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

Rng::result_type Rng::operator()() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

std::uint64_t derive_seed(std::uint64_t seed, std::uint32_t stage, std::uint32_t generation,
                          std::uint64_t index, StreamPurpose purpose) {
  // Chain the coordinates through the mixer so that every one of them changes every bit.
  std::uint64_t h = mix64(seed);
  h = mix64(h ^ static_cast<std::uint64_t>(purpose));
  h = mix64(h ^ stage);
  h = mix64(h ^ generation);
  h = mix64(h ^ index);
  return h;
}

Rng derive_rng(std::uint64_t seed, std::uint32_t stage, std::uint32_t generation,
               std::uint64_t index, StreamPurpose purpose) {
  return Rng(derive_seed(seed, stage, generation, index, purpose));
}

double uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

std::uint64_t uniform_index(Rng& rng, std::uint64_t n) {
  // Lemire's multiply-and-reject: unbiased without a division in the common case.
  Uint128 m = static_cast<Uint128>(rng()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<Uint128>(rng()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

bool bernoulli(Rng& rng, double p) {
  return uniform01(rng) < p;
}

}  // namespace snakebot
