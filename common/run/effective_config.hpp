// config.toml of a run folder (docs/formats.md "The run folder"): the run's effective
// configuration, every key with its value, written by evolve and read by a resume, the report and
// `eval --run`.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace snakebot {

inline constexpr const char* kConfigFile = "config.toml";
// The first line of the config.toml snakebot writes: what tells a run folder that never wrote a
// checkpoint from a folder of the user's that merely holds a config.toml.
inline constexpr const char* kConfigHeader =
    "# Effective configuration of this run (defaults filled in), written by snakebot.";

// Writes DIR/config.toml (the run's effective config, TOML text) atomically.
void write_config_toml(const std::filesystem::path& dir, const std::string& text);
// DIR/config.toml parsed (and completed as complete_legacy_config says); InputError
// "file:line: ..." when malformed or missing.
toml::table read_config_toml(const std::filesystem::path& dir);
// An effective config (`text` begins with kConfigHeader) written before issue 21 names neither
// scene.preset nor run.pool_from: its scene was easy-v1 (whose exit rule it could not write) and
// its pool the last generation's best. Adds scene.preset = "easy-v1" and run.pool_from =
// "last_generation" where absent, so that it reads as what the run did; any other config is left
// alone.
void complete_legacy_config(toml::table& config, std::string_view text);

}  // namespace snakebot
