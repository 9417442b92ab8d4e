// Typed, range-checked reading of TOML configuration tables. Every error names the file, the line
// and the key; keys nobody read are reported as unknown. What was read (with defaults filled in)
// is collected into `effective()`, which a run writes into its folder.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "common/base/errors.hpp"

namespace snakebot {

// Parses a TOML file; a syntax error becomes an InputError "file:line: ...", and so does a path
// that is not a regular file (a folder, a device such as /dev/null).
toml::table parse_toml_file(const std::string& path);
// Parses TOML text; `source` names it in errors.
toml::table parse_toml_text(std::string_view text, const std::string& source);

// Applies "dotted.key=value" (the value in TOML syntax; a bare word is taken as a string) onto a
// table, creating sub-tables as needed. Errors name the override.
void apply_override(toml::table& table, std::string_view assignment);

// "SOURCE:LINE: what" for the node `n` of a file read as `source`, or "--set KEY=VALUE: what" for
// a value apply_override set (a table it created is located by its first value that has a source).
std::string located_node_message(const toml::node* n, const std::string& source,
                                 const std::string& what);

// Whether apply_override set `n` (a table it created: its first value that has a source).
bool set_by_override(const toml::node& n);

// TOML text of a table of scalars and sub-tables (arrays as toml++ prints them), with every
// float in the shortest form that reads back bit-identical ("0.55", not "0.55000000000000004").
std::string format_toml(const toml::table& table);

// Every leaf of `table` as "dotted.key" -> its value's TOML text (arrays whole), for comparing two
// configs key by key.
std::map<std::string, std::string> flatten_toml(const toml::table& table);

// Where a value a TableReader read came from, by precedence: a --set override beats the file,
// the file beats the default.
enum class ValueOrigin : std::uint8_t { Default, File, Override };

class TableReader {
 public:
  // `table` must outlive the reader; `source` is the file name; `prefix` the dotted path of the
  // table inside the file ("" for the root).
  TableReader(const toml::table& table, std::string source, std::string prefix = "");

  double real(std::string_view key, double fallback, double lo, double hi);
  std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi);
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key, const std::string& fallback);

  // A string key restricted to the names of an enum's name table (common/base/name_table.hpp),
  // returned as their enum values.
  template <class E, std::size_t N>
  E choice(std::string_view key, E fallback,
           const std::array<std::pair<std::string_view, E>, N>& names) {
    return choice_in(key, fallback, std::span<const std::pair<std::string_view, E>>(names));
  }
  // The same with the names given here.
  template <class E>
  E choice(std::string_view key, E fallback,
           std::initializer_list<std::pair<std::string_view, E>> options) {
    return choice_in(
        key, fallback,
        std::span<const std::pair<std::string_view, E>>(options.begin(), options.size()));
  }

  // The reader of a sub-table (an empty one if the key is absent). Call finish() on it too.
  TableReader sub(std::string_view key);

  // Throws an InputError naming every key of this table that was never read.
  void finish() const;

  // The values read, defaults included, as a table (sub-tables are merged in by sub()).
  const toml::table& effective() const { return *effective_; }
  toml::table& effective() { return *effective_; }

  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

  // Where the value of `key` (of this table) came from.
  ValueOrigin origin(std::string_view key) const;

  // Throws an InputError on a rule between keys of this table, each read already: located at the
  // value of most precedence (--set, then the file), "what: KEY = V (--set), KEY = V (FILE:LINE),
  // KEY = V (default); fix".
  [[noreturn]] void fail_keys(std::initializer_list<std::string_view> keys, const std::string& what,
                              const std::string& fix) const;

  // How to give `key` the TOML value `value`, for a fix: "add --set gp.elitism=3" (its value was
  // the default), "give --set gp.elitism=3" (it came from --set), or "set gp.elitism = 3
  // (FILE:LINE) or add --set gp.elitism=3" (from the file).
  std::string fix_by_setting(std::string_view key, const std::string& value) const;

 private:
  template <class E>
  E choice_in(std::string_view key, E fallback,
              std::span<const std::pair<std::string_view, E>> options) {
    std::string fallback_name;
    for (const auto& [name, value] : options)
      if (value == fallback) fallback_name = std::string(name);
    const std::string got = string(key, fallback_name);
    for (const auto& [name, value] : options)
      if (name == got) return value;
    std::string names;
    for (const auto& [name, value] : options)
      names += (names.empty() ? "" : ", ") + std::string(name);
    fail(key, "must be one of " + names + ", not \"" + excerpt(got) + "\"");
  }
  const toml::node* find(std::string_view key);
  // "file:line: what", or "--set key=value: what" for a value from the command line.
  std::string where(const toml::node* n, const std::string& what) const;
  std::string full_key(std::string_view key) const;

  const toml::table* table_;
  std::string source_;
  std::string prefix_;
  std::vector<std::string> read_;
  std::shared_ptr<toml::table> root_effective_;  // shared by a reader and its sub-readers
  // Every dotted key asked for by this reader and its sub-readers, for suggestions.
  std::shared_ptr<std::vector<std::string>> all_read_;
  toml::table* effective_;  // this reader's table inside it
};

}  // namespace snakebot
