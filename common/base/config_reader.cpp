#include "common/base/config_reader.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/base/suggest.hpp"
#include "common/base/text_file.hpp"

namespace snakebot {

namespace {
long line_of(const toml::node& n) {
  return static_cast<long>(n.source().begin.line);
}

// toml++'s description can quote the offending text: cut, like every quoted value.
std::string description(const toml::parse_error& e) {
  return excerpt(e.description(), 200);
}

std::string describe_parse_error(const toml::parse_error& e, const std::string& source) {
  return located(source, static_cast<long>(e.source().begin.line), description(e));
}
}  // namespace

toml::table parse_toml_file(const std::string& path) {
  // Read as a whole regular file first: toml++ takes a folder, or /dev/null, for an empty file.
  return parse_toml_text(read_text_file(path), path);
}

toml::table parse_toml_text(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(describe_parse_error(e, source));
  }
}

void apply_override(toml::table& table, std::string_view assignment) {
  const auto eq = assignment.find('=');
  // Also the source of the parsed value, which TableReader::where() recognises by its prefix.
  const std::string where = "--set " + excerpt(assignment, 120);
  if (eq == std::string_view::npos || eq == 0) throw InputError(where + ": expected key=value");
  // The key in TOML's own syntax: dotted, and quoted where a part holds a dot
  // (set."gp.population_size"). Parsed by toml++ as `KEY = 0`, then read back part by part.
  std::vector<std::string> parts;
  try {
    const toml::table shape =
        toml::parse(std::string(assignment.substr(0, eq)) + " = 0", std::string_view(where));
    for (const toml::table* level = &shape; level != nullptr;) {
      if (level->size() != 1) throw InputError(where + ": expected one key before '='");
      const toml::table* next = nullptr;
      for (auto&& [part, node] : *level) {
        parts.emplace_back(part.str());
        next = node.as_table();
      }
      level = next;
    }
  } catch (const toml::parse_error& e) {
    throw InputError(where + ": malformed key: " + description(e));
  }
  std::string value(assignment.substr(eq + 1));
  // Parse the value as TOML; a bare word that is not TOML is taken as a string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, std::string_view(where));
  } catch (const toml::parse_error&) {
    try {
      // The bare word without the spaces around it (`--set run.approach = gt`).
      const auto first = value.find_first_not_of(" \t");
      const auto last = value.find_last_not_of(" \t");
      const std::string word =
          first == std::string::npos ? std::string() : value.substr(first, last - first + 1);
      std::string quoted = "v = \"";
      for (char c : word)
        quoted += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
      parsed = toml::parse(quoted + "\"", std::string_view(where));
    } catch (const toml::parse_error& e) {
      throw InputError(where + ": " + description(e));
    }
  }
  // Walk the dotted path, creating tables.
  toml::table* t = &table;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty()) throw InputError(where + ": empty key component");
    if (i + 1 == parts.size()) {
      // Moved, not copied: a copy would lose the node's source ("--set ..."), used in errors.
      t->insert_or_assign(part, std::move(*parsed.get("v")));
      return;
    }
    toml::node* next = t->get(part);
    if (next == nullptr) {
      t->insert(part, toml::table{});
      next = t->get(part);
    }
    if (!next->is_table()) throw InputError(where + ": \"" + excerpt(part) + "\" is not a table");
    t = next->as_table();
  }
}

TableReader::TableReader(const toml::table& table, std::string source, std::string prefix)
    : table_(&table),
      source_(std::move(source)),
      prefix_(std::move(prefix)),
      root_effective_(std::make_shared<toml::table>()),
      all_read_(std::make_shared<std::vector<std::string>>()),
      effective_(root_effective_.get()) {}

std::string TableReader::full_key(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

namespace {
// A value given on the command line (apply_override) carries "--set ..." as its source.
bool from_override(const toml::node& n) {
  return n.source().path && n.source().path->rfind("--set ", 0) == 0;
}

// The node that locates `n` in messages: `n`, or for a table that apply_override created (it has
// no source), its first value that has one.
const toml::node* located_node(const toml::node* n) {
  if (n == nullptr || n->source().path || !n->is_table()) return n;
  for (const auto& [k, v] : *n->as_table())
    if (const toml::node* inner = located_node(&v); inner != nullptr && inner->source().path)
      return inner;
  return n;
}

// The dotted path below `t` of its only value, if it holds exactly one ("gravity_m_s2").
std::optional<std::string> only_leaf(const toml::table& t) {
  if (t.size() != 1) return std::nullopt;
  for (auto&& [k, v] : t) {
    const toml::table* sub = v.as_table();
    if (sub == nullptr) return std::string(k.str());
    const auto below = only_leaf(*sub);
    if (!below) return std::nullopt;
    return std::string(k.str()) + "." + *below;
  }
  return std::nullopt;
}
}  // namespace

std::string located_node_message(const toml::node* n, const std::string& source,
                                 const std::string& what) {
  n = located_node(n);
  if (n != nullptr && from_override(*n)) return *n->source().path + ": " + what;
  return located(source, n != nullptr ? line_of(*n) : 0, what);
}

bool set_by_override(const toml::node& n) {
  return from_override(*located_node(&n));
}

std::string TableReader::where(const toml::node* n, const std::string& what) const {
  return located_node_message(n, source_, what);
}

void TableReader::fail(std::string_view key, const std::string& what) const {
  throw InputError(where(table_->get(key), "key \"" + excerpt(full_key(key)) + "\" " + what));
}

ValueOrigin TableReader::origin(std::string_view key) const {
  const toml::node* n = table_->get(key);
  if (n == nullptr) return ValueOrigin::Default;
  return from_override(*n) ? ValueOrigin::Override : ValueOrigin::File;
}

void TableReader::fail_keys(std::initializer_list<std::string_view> keys, const std::string& what,
                            const std::string& fix) const {
  // The message is located where the user most likely just wrote: an override, else the file.
  const toml::node* at = nullptr;
  for (const ValueOrigin wanted : {ValueOrigin::Override, ValueOrigin::File})
    for (const std::string_view k : keys)
      if (at == nullptr && origin(k) == wanted) at = table_->get(k);
  std::string values;
  for (const std::string_view k : keys) {
    std::string value = "?";
    if (const toml::node* v = effective_->get(k)) {
      if (const auto d = v->value_exact<double>()) {
        value = format_double(*d);
      } else {
        std::ostringstream os;
        v->visit([&](const auto& node) { os << toml::toml_formatter(node); });
        value = os.str();
      }
    }
    std::string from = "default";
    if (origin(k) == ValueOrigin::Override) from = "--set";
    if (origin(k) == ValueOrigin::File)
      from = source_ + ":" + std::to_string(line_of(*table_->get(k)));
    values += (values.empty() ? "" : ", ") + full_key(k) + " = " + value + " (" + from + ")";
  }
  throw InputError(where(at, what + ": " + values + "; " + fix));
}

std::string TableReader::fix_by_setting(std::string_view key, const std::string& value) const {
  const std::string set = "--set " + full_key(key) + "=" + value;
  switch (origin(key)) {
    case ValueOrigin::Default:
      return "add " + set;
    case ValueOrigin::Override:
      return "give " + set + " instead";
    case ValueOrigin::File:
      break;
  }
  return "set " + full_key(key) + " = " + value + " (" + source_ + ":" +
         std::to_string(line_of(*table_->get(key))) + ") or add " + set;
}

const toml::node* TableReader::find(std::string_view key) {
  read_.emplace_back(key);
  all_read_->push_back(full_key(key));
  return table_->get(key);
}

double TableReader::real(std::string_view key, double fallback, double lo, double hi) {
  const toml::node* n = find(key);
  double v = fallback;
  if (n != nullptr) {
    if (auto d = n->value_exact<double>()) {
      v = *d;
    } else if (auto i = n->value_exact<std::int64_t>()) {
      v = static_cast<double>(*i);
    } else {
      fail(key, "must be a number");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream os;
      os.precision(17);
      os << "= " << v << " is out of range [" << lo << ", " << hi << "]";
      fail(key, os.str());
    }
  }
  effective_->insert_or_assign(std::string(key), v);
  return v;
}

std::int64_t TableReader::integer(std::string_view key, std::int64_t fallback, std::int64_t lo,
                                  std::int64_t hi) {
  const toml::node* n = find(key);
  std::int64_t v = fallback;
  if (n != nullptr) {
    auto i = n->value_exact<std::int64_t>();
    if (!i) fail(key, "must be an integer");
    v = *i;
    if (v < lo || v > hi)
      fail(key, "= " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
  }
  effective_->insert_or_assign(std::string(key), v);
  return v;
}

bool TableReader::boolean(std::string_view key, bool fallback) {
  const toml::node* n = find(key);
  bool v = fallback;
  if (n != nullptr) {
    auto b = n->value_exact<bool>();
    if (!b) fail(key, "must be true or false");
    v = *b;
  }
  effective_->insert_or_assign(std::string(key), v);
  return v;
}

std::string TableReader::string(std::string_view key, const std::string& fallback) {
  const toml::node* n = find(key);
  std::string v = fallback;
  if (n != nullptr) {
    auto s = n->value_exact<std::string>();
    if (!s) fail(key, "must be a string");
    v = *s;
  }
  effective_->insert_or_assign(std::string(key), v);
  return v;
}

TableReader TableReader::sub(std::string_view key) {
  static const toml::table kEmpty;
  const toml::node* n = find(key);
  if (n != nullptr && !n->is_table()) fail(key, "must be a table");
  TableReader child(n != nullptr ? *n->as_table() : kEmpty, source_, full_key(key));
  if (!effective_->contains(key)) effective_->insert(std::string(key), toml::table{});
  child.root_effective_ = root_effective_;
  child.all_read_ = all_read_;
  child.effective_ = effective_->get(key)->as_table();
  return child;
}

namespace {
void format_table(const toml::table& t, const std::string& path, std::string& out) {
  // Scalars first: in TOML they belong to the table header above them.
  for (const auto& [k, v] : t) {
    if (v.is_table()) continue;
    std::ostringstream value;
    if (const auto d = v.value_exact<double>()) {
      std::string text = format_double(*d);
      // "2" would read back as an integer.
      if (text.find_first_of(".eni") == std::string::npos) text += ".0";
      value << text;
    } else {
      v.visit([&](const auto& node) { value << toml::toml_formatter(node); });
    }
    out += std::string(k.str()) + " = " + value.str() + "\n";
  }
  for (const auto& [k, v] : t) {
    const toml::table* sub = v.as_table();
    if (sub == nullptr) continue;
    const std::string name =
        path.empty() ? std::string(k.str()) : path + "." + std::string(k.str());
    out += (out.empty() ? "[" : "\n[") + name + "]\n";
    format_table(*sub, name, out);
  }
}

std::string join_keys(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys)
    out += (out.empty() ? "" : ", ") + k;
  return out;
}
}  // namespace

std::string format_toml(const toml::table& table) {
  std::string out;
  format_table(table, "", out);
  return out;
}

namespace {
void flatten_into(const toml::table& t, const std::string& prefix,
                  std::map<std::string, std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = v.as_table()) {
      flatten_into(*sub, key, out);
    } else {
      std::ostringstream os;
      v.visit([&](const auto& node) { os << toml::toml_formatter(node); });
      out[key] = os.str();
    }
  }
}
}  // namespace

std::map<std::string, std::string> flatten_toml(const toml::table& table) {
  std::map<std::string, std::string> out;
  flatten_into(table, "", out);
  return out;
}

void TableReader::finish() const {
  for (const auto& [k, node] : *table_) {
    if (std::find(read_.begin(), read_.end(), k.str()) != read_.end()) continue;
    // Every known key of this table was asked for (with its default), so read_ lists them.
    std::vector<std::string> known;
    for (const std::string& r : read_)
      if (std::find(known.begin(), known.end(), r) == known.end()) known.push_back(r);
    const std::string name = excerpt(full_key(k.str()));
    const toml::table* unknown_table = node.as_table();
    if (unknown_table == nullptr) {
      std::string hint;
      if (const auto near = closest_name(k.str(), known))
        hint = "; did you mean \"" + full_key(*near) + "\"?";
      else if (!known.empty())
        hint = " (the keys here are " + join_keys(known) + ")";
      throw InputError(where(&node, "unknown key \"" + name + "\"" + hint));
    }
    // An unknown table: a misspelt table name ("phys", "GP"), or a key put in the wrong table.
    // The suggestion is the whole key when the table holds one value, as a --set gives it.
    const std::optional<std::string> leaf = only_leaf(*unknown_table);
    std::optional<std::string> suggestion;
    if (const auto near = closest_name(k.str(), known)) {
      suggestion = leaf ? "\"" + full_key(*near) + "." + *leaf + "\"" : "[" + full_key(*near) + "]";
    } else if (leaf) {
      // The same key under another table: "phyiscs_x.gravity_m_s2" -> "physics.gravity_m_s2".
      const std::string scope = prefix_.empty() ? std::string() : prefix_ + ".";
      for (const std::string& r : *all_read_) {
        const bool here = r.rfind(scope, 0) == 0;
        const std::string tail = "." + *leaf;
        if (here && r.size() > tail.size() &&
            r.compare(r.size() - tail.size(), tail.size(), tail) == 0) {
          suggestion = "\"" + r + "\"";
          break;
        }
      }
    }
    std::string hint;
    if (suggestion)
      hint = "; did you mean " + *suggestion + "?";
    else if (!known.empty())
      hint = " (the keys here are " + join_keys(known) + ")";
    throw InputError(where(&node, "unknown table \"" + name + "\"" + hint));
  }
}

}  // namespace snakebot
