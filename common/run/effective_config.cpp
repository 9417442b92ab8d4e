#include "common/run/effective_config.hpp"

#include "common/base/config_reader.hpp"
#include "common/base/text_file.hpp"

namespace snakebot {

namespace fs = std::filesystem;

void write_config_toml(const fs::path& dir, const std::string& text) {
  write_file_atomically((dir / kConfigFile).string(), text);
}

toml::table read_config_toml(const fs::path& dir) {
  const std::string path = (dir / kConfigFile).string();
  toml::table config = parse_toml_file(path);
  complete_legacy_config(config, read_text_file(path));
  return config;
}

void complete_legacy_config(toml::table& config, std::string_view text) {
  if (text.rfind(kConfigHeader, 0) != 0) return;
  // Each key added since, with the value that gives what the run did before it existed.
  const auto complete = [&config](const char* table, const char* key, const char* value) {
    if (!config.contains(table)) config.insert(table, toml::table{});
    toml::table* t = config[table].as_table();
    if (t != nullptr && !t->contains(key)) t->insert(key, value);
  };
  complete("scene", "preset", "easy-v1");
  complete("run", "pool_from", "last_generation");
}

}  // namespace snakebot
