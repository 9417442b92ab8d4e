#include "common/genome/genome_key.hpp"

#include <charconv>
#include <cstdio>

#include "common/base/random.hpp"

namespace snakebot {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

GenomeKey genome_key(std::string_view xml) {
  // A second hash with a different structure, so that a collision needs both to collide.
  std::uint64_t h = 0x243f6a8885a308d3ULL;
  for (unsigned char c : xml)
    h = mix64(h ^ c) * 31;
  return GenomeKey{fnv1a64(xml), mix64(h ^ xml.size())};
}

std::string to_hex(const GenomeKey& k) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(k.high),
                static_cast<unsigned long long>(k.low));
  return buf;
}

bool key_from_hex(std::string_view hex, GenomeKey& out) {
  if (hex.size() != 32) return false;
  const auto parse = [](std::string_view s, std::uint64_t& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 16);
    return ec == std::errc() && end == s.data() + s.size();
  };
  return parse(hex.substr(0, 16), out.high) && parse(hex.substr(16), out.low);
}

}  // namespace snakebot
