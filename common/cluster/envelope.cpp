#include "common/cluster/envelope.hpp"

#include <charconv>
#include <cmath>

#include "common/base/errors.hpp"

namespace snakebot {

namespace {

constexpr std::string_view kUsage = " usage=";

void append_number(std::string& out, double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, ec == std::errc() ? end : buf);
}

// "CPU_S,PEAK_RSS_MIB": two finite numbers, 0 or more.
std::optional<ProcessUsage> parse_usage(std::string_view text) {
  const auto comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  ProcessUsage u;
  const auto read = [](std::string_view t, double& v) {
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size() && std::isfinite(v) && v >= 0;
  };
  if (!read(text.substr(0, comma), u.cpu_seconds) || !read(text.substr(comma + 1), u.peak_rss_mib))
    return std::nullopt;
  return u;
}

}  // namespace

std::string seal(std::uint64_t id, std::string_view payload) {
  std::string out = std::to_string(id);
  out += '\n';
  out += payload;
  return out;
}

std::string seal(std::uint64_t id, std::string_view payload, const ProcessUsage& usage) {
  std::string out = std::to_string(id);
  out += kUsage;
  append_number(out, usage.cpu_seconds);
  out += ',';
  append_number(out, usage.peak_rss_mib);
  out += '\n';
  out += payload;
  return out;
}

Envelope open(const std::vector<char>& bytes, const std::string& source) {
  const std::string_view text(bytes.data(), bytes.size());
  const auto nl = text.find('\n');
  if (nl == std::string_view::npos || nl == 0)
    throw InputError(source + ": malformed message: no job id line");
  const std::string_view head = text.substr(0, nl);
  const auto space = head.find(' ');
  const std::string_view id = head.substr(0, space);
  Envelope e;
  const auto [end, ec] = std::from_chars(id.data(), id.data() + id.size(), e.id);
  if (id.empty() || ec != std::errc() || end != id.data() + id.size())
    throw InputError(source + ": malformed message: bad job id \"" + excerpt(head) + "\"");
  if (space != std::string_view::npos) {
    const std::string_view rest = head.substr(space);
    if (!rest.starts_with(kUsage) || !(e.sender_usage = parse_usage(rest.substr(kUsage.size()))))
      throw InputError(source + ": malformed message: bad usage \"" + excerpt(rest.substr(1)) +
                       "\" after job id " + std::to_string(e.id) +
                       " (expected usage=CPU_SECONDS,PEAK_RSS_MIB)");
  }
  e.payload = std::string(text.substr(nl + 1));
  return e;
}

}  // namespace snakebot
