#include "common/cluster/protocol.hpp"

#include <charconv>
#include <map>

#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/genome/genome_xml.hpp"

namespace snakebot {

namespace {

// The header line split into its key=value fields; the first word names the message kind.
struct Header {
  std::map<std::string, std::string, std::less<>> fields;
  std::string_view rest;  // everything after the header line
};

Header parse_header(std::string_view payload, std::string_view kind, const std::string& source) {
  const auto nl = payload.find('\n');
  const std::string_view line = payload.substr(0, nl);
  Header h;
  h.rest = nl == std::string_view::npos ? std::string_view() : payload.substr(nl + 1);
  std::size_t pos = 0;
  bool first = true;
  while (pos < line.size()) {
    const auto space = line.find(' ', pos);
    const std::string_view word =
        line.substr(pos, space == std::string_view::npos ? line.size() - pos : space - pos);
    pos = space == std::string_view::npos ? line.size() : space + 1;
    if (word.empty()) continue;
    if (first) {
      if (word != kind)
        throw InputError(source + ": expected a \"" + std::string(kind) + "\" message, got \"" +
                         excerpt(word) + "\"");
      first = false;
      continue;
    }
    const auto eq = word.find('=');
    if (eq == std::string_view::npos || eq == 0)
      throw InputError(source + ": malformed field \"" + excerpt(word) + "\"");
    h.fields.emplace(std::string(word.substr(0, eq)), std::string(word.substr(eq + 1)));
  }
  if (first) throw InputError(source + ": empty " + std::string(kind) + " message");
  return h;
}

const std::string& field(const Header& h, std::string_view key, const std::string& source) {
  const auto it = h.fields.find(key);
  if (it == h.fields.end())
    throw InputError(source + ": field \"" + std::string(key) + "\" is missing");
  return it->second;
}

template <class T>
T number(const Header& h, std::string_view key, const std::string& source) {
  const std::string& text = field(h, key, source);
  const std::optional<T> v = parse_number<T>(text);
  if (!v)
    throw InputError(source + ": field \"" + std::string(key) + "\" = \"" + excerpt(text) +
                     "\" is not a number");
  return *v;
}

}  // namespace

namespace {

std::string encode_trial(const TrialSpec& spec, std::string_view genome_xml) {
  std::string out = "trial scene=";
  out += name(spec.scene.kind);
  out += " terrain=";
  out += name(spec.scene.terrain);
  out += " map_seed=" + std::to_string(spec.scene.map_seed);
  out += " trial_seed=" + std::to_string(spec.trial_seed);
  out += '\n';
  out += genome_xml;
  return out;
}

}  // namespace

std::string encode_request(const TrialRequest& r) {
  return encode_trial(r.spec, r.genome_xml);
}

std::string encode_job(const TrialJob& job) {
  if (job.genome_xml != nullptr) return encode_trial(job.trial, *job.genome_xml);
  return encode_trial(job.trial, genome_to_xml(*job.genome));
}

TrialRequest decode_request(std::string_view payload, const std::string& source) {
  const Header h = parse_header(payload, "trial", source);
  TrialRequest r;
  const auto kind = scene_kind_from_name(field(h, "scene", source));
  if (!kind)
    throw InputError(source + ": unknown scene \"" + excerpt(field(h, "scene", source)) + "\"");
  const auto terrain = terrain_from_name(field(h, "terrain", source));
  if (!terrain)
    throw InputError(source + ": unknown terrain \"" + excerpt(field(h, "terrain", source)) + "\"");
  r.spec.scene.kind = *kind;
  r.spec.scene.terrain = *terrain;
  r.spec.scene.map_seed = number<std::uint64_t>(h, "map_seed", source);
  r.spec.trial_seed = number<std::uint64_t>(h, "trial_seed", source);
  r.genome_xml = std::string(h.rest);
  if (r.genome_xml.empty()) throw InputError(source + ": trial request without a genome");
  return r;
}

std::string encode_result(const TrialResult& r) {
  std::string out = "result status=";
  out += name(r.status);
  out += " fitness=" + format_double(r.fitness);
  out += " progress=" + format_double(r.progress_m);
  out += " distance=" + format_double(r.distance_m);
  out += " peak=" + format_double(r.peak_progress_m);
  out += " height=" + format_double(r.peak_height_m);
  out += " activations=" + std::to_string(r.sensor_activations);
  out += " steps=" + std::to_string(r.control_steps);
  out += " simulated=" + format_double(r.simulated_s);
  out += " exit=" + (r.exit_time_s ? format_double(*r.exit_time_s) : std::string("none"));
  out += " hash=" + std::to_string(r.pose_hash);
  out += '\n';
  out += r.message;
  return out;
}

TrialResult decode_result(std::string_view payload, const std::string& source) {
  const Header h = parse_header(payload, "result", source);
  TrialResult r;
  const auto status = trial_status_from_name(field(h, "status", source));
  if (!status)
    throw InputError(source + ": unknown status \"" + excerpt(field(h, "status", source)) + "\"");
  r.status = *status;
  r.fitness = number<double>(h, "fitness", source);
  r.progress_m = number<double>(h, "progress", source);
  r.distance_m = number<double>(h, "distance", source);
  r.peak_progress_m = number<double>(h, "peak", source);
  r.peak_height_m = number<double>(h, "height", source);
  r.sensor_activations = number<int>(h, "activations", source);
  r.control_steps = number<int>(h, "steps", source);
  r.simulated_s = number<double>(h, "simulated", source);
  if (field(h, "exit", source) != "none") r.exit_time_s = number<double>(h, "exit", source);
  r.pose_hash = number<std::uint64_t>(h, "hash", source);
  r.message = std::string(h.rest);
  return r;
}

}  // namespace snakebot
