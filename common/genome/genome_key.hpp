// A 128-bit key of a genome's canonical XML: identical genomes get the same key, so their trial
// results are reused instead of simulated again.
#pragma once

#include <compare>
#include <cstdint>
#include <string>
#include <string_view>

namespace snakebot {

struct GenomeKey {
  std::uint64_t high = 0;
  std::uint64_t low = 0;
  auto operator<=>(const GenomeKey&) const = default;
};

// Two independent 64-bit hashes (FNV-1a and a mixed polynomial) of the bytes.
GenomeKey genome_key(std::string_view xml);
std::string to_hex(const GenomeKey& k);
// Parses 32 hex digits; nothing on malformed text.
bool key_from_hex(std::string_view hex, GenomeKey& out);

// FNV-1a 64 of the bytes (also the checkpoint's digest).
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace snakebot
