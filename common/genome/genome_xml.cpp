#include "common/genome/genome_xml.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/base/errors.hpp"
#include "common/base/text_file.hpp"

namespace snakebot {

namespace {

// Whether a <genome> element must carry its own version (standalone, embedded) or may inherit
// the one of its <genomes> parent.
enum class VersionRule : std::uint8_t { Required, Inherited };

// Everything a reader needs to say where a problem is.
struct ReadContext {
  const std::string& source;
  std::string_view text;
  const GenomeRules& rules;

  long line(const pugi::xml_node& node) const { return line_of_offset(text, node.offset_debug()); }
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const {
    throw InputError(located(source, line(node), what));
  }
  [[noreturn]] void fail_at(std::ptrdiff_t offset, const std::string& what) const {
    throw InputError(located(source, line_of_offset(text, offset), what));
  }
};

std::string_view trimmed(std::string_view s) {
  constexpr std::string_view kSpace = " \t\r\n";
  const std::size_t first = s.find_first_not_of(kSpace);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(kSpace) - first + 1);
}

// "<name>" of an element, printable.
std::string element(const pugi::xml_node& node) {
  std::string out(1, '<');
  out += excerpt(node.name());
  out += '>';
  return out;
}

enum class NumberStatus : std::uint8_t { Ok, NotANumber, OutOfRange, NotFinite };

// Parses the whole of `s` as a decimal double (std::from_chars: no sign '+', no spaces).
NumberStatus parse_double(std::string_view s, double& out) {
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, out, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return NumberStatus::OutOfRange;
  if (ec != std::errc() || ptr != end) return NumberStatus::NotANumber;
  if (!std::isfinite(out)) return NumberStatus::NotFinite;
  return NumberStatus::Ok;
}

double read_real(const ReadContext& ctx, const pugi::xml_node& node, const pugi::xml_attribute& a) {
  double v = 0.0;
  const std::string what =
      element(node) + " attribute " + excerpt(a.name()) + "=\"" + excerpt(a.value()) + "\"";
  switch (parse_double(a.value(), v)) {
    case NumberStatus::Ok:
      return v;
    case NumberStatus::NotANumber:
      ctx.fail(node, what + " is not a decimal number");
    case NumberStatus::OutOfRange:
      ctx.fail(node, what + " is out of the range of a double");
    case NumberStatus::NotFinite:
      ctx.fail(node, what + " is not finite");
  }
  ctx.fail(node, what + " is not a decimal number");
}

// Checks that `node` carries only attributes of `allowed`, each at most once.
void check_attributes(const ReadContext& ctx, const pugi::xml_node& node,
                      std::initializer_list<std::string_view> allowed) {
  for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute()) {
    bool known = false;
    for (std::string_view name : allowed)
      known = known || name == a.name();
    if (!known) {
      std::string list;
      for (std::string_view name : allowed)
        list += (list.empty() ? "" : ", ") + std::string(name);
      ctx.fail(node, element(node) + " has an unexpected attribute " + excerpt(a.name()) +
                         (list.empty() ? " (it takes none)" : " (allowed: " + list + ")"));
    }
    for (pugi::xml_attribute b = a.next_attribute(); b; b = b.next_attribute())
      if (std::strcmp(a.name(), b.name()) == 0)
        ctx.fail(node, element(node) + " has attribute " + a.name() + " twice");
  }
}

pugi::xml_attribute required_attribute(const ReadContext& ctx, const pugi::xml_node& node,
                                       const char* name) {
  pugi::xml_attribute a = node.attribute(name);
  if (!a) ctx.fail(node, element(node) + " misses the attribute " + name);
  return a;
}

// The element children of `node`; any text inside it is an error.
std::vector<pugi::xml_node> element_children(const ReadContext& ctx, const pugi::xml_node& node) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_element)
      out.push_back(c);
    else if ((c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) &&
             !trimmed(c.value()).empty()) {
      // Whitespace is layout (kept only if the caller parsed with parse_ws_pcdata); other text is
      // an error. Point at the text itself, not at the whitespace that leads to it.
      const std::string_view text = c.value();
      const std::size_t lead = std::min(text.find_first_not_of(" \t\r\n"), text.size());
      const std::ptrdiff_t at = c.offset_debug();
      ctx.fail_at(at < 0 ? at : at + static_cast<std::ptrdiff_t>(lead),
                  "unexpected text \"" + excerpt(trimmed(text)) + "\" inside " + element(node));
    }
  }
  return out;
}

std::string allowed_symbols(TreeRole role, Sensing sensing) {
  std::string list;
  for (std::size_t i = 0; i < kSymbolCount; ++i) {
    const auto s = static_cast<Symbol>(i);
    if (symbol_allowed(s, role, sensing))
      list += (list.empty() ? "" : ", ") + std::string(symbol_name(s));
  }
  return list;
}

// Reads the expression under a <horizontal> or <vertical> element into prefix order, checking
// names, arities, typing, constants and limits. Iterative: hostile nesting cannot exhaust the
// stack.
Tree read_tree(const ReadContext& ctx, const pugi::xml_node& holder, TreeRole role) {
  check_attributes(ctx, holder, {});
  const std::vector<pugi::xml_node> roots = element_children(ctx, holder);
  if (roots.size() != 1)
    ctx.fail(holder, element(holder) + " must hold exactly one expression, it holds " +
                         std::to_string(roots.size()));
  const std::string tree_name = std::string(role_name(role)) + " tree";
  const TreeLimits& limits = ctx.rules.limits;

  struct Pending {
    pugi::xml_node node;
    int depth;  // root = 1
  };
  std::vector<Pending> stack{{roots.front(), 1}};
  Tree tree;
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const std::optional<Symbol> symbol = symbol_from_name(p.node.name());
    if (!symbol)
      ctx.fail(p.node, "unknown element " + element(p.node) + " in the " + tree_name +
                           " (allowed: " + allowed_symbols(role, ctx.rules.sensing) + ")");
    if (*symbol == Symbol::Adf && role != TreeRole::Vertical)
      ctx.fail(p.node, "<adf/> is allowed only in the vertical tree");
    if (*symbol == Symbol::Lrf && ctx.rules.sensing != Sensing::On)
      ctx.fail(p.node, "<lrf/> (the LRF terminal) is not allowed: sensing is off (stage 1)");
    if (p.depth > limits.max_depth)
      ctx.fail(p.node, "the " + tree_name + " is deeper than the limit of " +
                           std::to_string(limits.max_depth) + " levels");
    if (tree.nodes.size() >= limits.max_size)
      ctx.fail(p.node, "the " + tree_name + " has more than the limit of " +
                           std::to_string(limits.max_size) + " nodes");

    Node n{*symbol, 0.0};
    if (*symbol == Symbol::Constant) {
      check_attributes(ctx, p.node, {"value"});
      n.value = read_real(ctx, p.node, required_attribute(ctx, p.node, "value"));
    } else {
      check_attributes(ctx, p.node, {});
    }
    const std::vector<pugi::xml_node> children = element_children(ctx, p.node);
    const int want = arity(*symbol);
    if (static_cast<int>(children.size()) != want)
      ctx.fail(p.node, element(p.node) + " takes " + std::to_string(want) +
                           (want == 1 ? " operand" : " operands") + ", it has " +
                           std::to_string(children.size()));
    tree.nodes.push_back(n);
    // Children pushed last-first so that the first operand is read next (prefix order).
    for (auto c = children.rbegin(); c != children.rend(); ++c)
      stack.push_back({*c, p.depth + 1});
  }
  return tree;
}

std::uint8_t read_allele(const ReadContext& ctx, const pugi::xml_node& lrf, const char* name) {
  const pugi::xml_attribute a = required_attribute(ctx, lrf, name);
  const std::string_view s = a.value();
  unsigned v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || v > 255)
    ctx.fail(lrf, "<lrf> attribute " + std::string(name) + "=\"" + excerpt(s) +
                      "\" is not an allele (an integer 0..255)");
  return static_cast<std::uint8_t>(v);
}

LrfChromosome read_lrf(const ReadContext& ctx, const pugi::xml_node& lrf) {
  check_attributes(ctx, lrf, {"orientation", "range", "threshold"});
  if (!element_children(ctx, lrf).empty())
    ctx.fail(lrf, "<lrf> (the LRF chromosome) takes no elements inside it");
  LrfChromosome c;
  c[LrfAllele::Orientation] = read_allele(ctx, lrf, "orientation");
  c[LrfAllele::Range] = read_allele(ctx, lrf, "range");
  c[LrfAllele::Threshold] = read_allele(ctx, lrf, "threshold");
  return c;
}

// The format version of `node`: its own attribute, or (VersionRule::Inherited) `inherited` when it
// has none. Only kGenomeFormatVersion and the convertible version 1 are accepted.
int check_version(const ReadContext& ctx, const pugi::xml_node& node, VersionRule rule,
                  int inherited = kGenomeFormatVersion) {
  const pugi::xml_attribute a = node.attribute("version");
  if (!a) {
    if (rule == VersionRule::Inherited) return inherited;
    ctx.fail(node, element(node) + " misses the attribute version (this snakebot reads version " +
                       std::to_string(kGenomeFormatVersion) + ")");
  }
  const std::string_view s = a.value();
  int v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size())
    ctx.fail(node, element(node) + " attribute version=\"" + excerpt(s) + "\" is not an integer");
  if (v != kGenomeFormatVersion && v != kGenomeFormatVersion1)
    ctx.fail(node, "unsupported genome format version " + std::to_string(v) +
                       " (this snakebot reads version " + std::to_string(kGenomeFormatVersion) +
                       ", and converts sensorless genomes of version 1)");
  return v;
}

// A version-1 genome in today's naming, or the reason it cannot be converted.
Genome converted_from_version1(const ReadContext& ctx, const pugi::xml_node& g, const Genome& old) {
  if (old.horizontal.contains(Symbol::Lrf) || old.vertical.contains(Symbol::Lrf))
    ctx.fail(g,
             "this version-1 genome uses the LRF terminal: version 1 timed each LRF on the "
             "other actuator, so no conversion keeps what it senses; only sensorless "
             "version-1 genomes are converted (docs/formats.md \"Genome format\"); evolve it again "
             "with this snakebot");
  Genome out = convert_version1_genome(old);
  if (const auto problem = check_genome(out, ctx.rules))
    ctx.fail(g, "this version-1 genome, converted to version " +
                    std::to_string(kGenomeFormatVersion) +
                    " (docs/formats.md \"Genome format\"), breaks "
                    "the rules: its " +
                    *problem);
  return out;
}

GenomeRecord read_genome_element(const ReadContext& ctx, const pugi::xml_node& g, VersionRule rule,
                                 int inherited = kGenomeFormatVersion) {
  if (std::strcmp(g.name(), "genome") != 0) ctx.fail(g, "expected <genome>, found " + element(g));
  check_attributes(ctx, g, {"version", "fitness", "label", "recorded_fitness"});
  const int version = check_version(ctx, g, rule, inherited);
  GenomeRecord r;
  if (const pugi::xml_attribute f = g.attribute("fitness")) r.fitness = read_real(ctx, g, f);
  if (const pugi::xml_attribute f = g.attribute("recorded_fitness"))
    r.recorded_fitness = read_real(ctx, g, f);
  r.label = g.attribute("label").value();

  // Exactly <lrf>, <horizontal>, <vertical>, in this order.
  const std::vector<pugi::xml_node> parts = element_children(ctx, g);
  constexpr std::array<const char*, 3> kParts = {"lrf", "horizontal", "vertical"};
  for (std::size_t i = 0; i < kParts.size(); ++i) {
    if (i >= parts.size()) ctx.fail(g, "<genome> misses <" + std::string(kParts[i]) + ">");
    if (std::strcmp(parts[i].name(), kParts[i]) != 0)
      ctx.fail(parts[i], "expected <" + std::string(kParts[i]) + "> as element " +
                             std::to_string(i + 1) + " of <genome>, found <" +
                             excerpt(parts[i].name()) + "> (order: lrf, horizontal, vertical)");
  }
  if (parts.size() > kParts.size())
    ctx.fail(parts[kParts.size()], "unexpected element " + element(parts[kParts.size()]) +
                                       " after <vertical> in <genome>");
  r.genome.lrf = read_lrf(ctx, parts[0]);
  if (version == kGenomeFormatVersion1) {
    // Version 1's trees obey version 1's typing (ADF in its vertical tree) before conversion;
    // limits and sensing are checked on the converted genome.
    const GenomeRules v1_rules{Sensing::On, TreeLimits{INT_MAX, SIZE_MAX}};
    const ReadContext v1{ctx.source, ctx.text, v1_rules};
    r.genome.horizontal = read_tree(v1, parts[1], TreeRole::Horizontal);
    r.genome.vertical = read_tree(v1, parts[2], TreeRole::Vertical);
    r.genome = converted_from_version1(ctx, g, r.genome);
    return r;
  }
  r.genome.horizontal = read_tree(ctx, parts[1], TreeRole::Horizontal);
  r.genome.vertical = read_tree(ctx, parts[2], TreeRole::Vertical);
  return r;
}

std::vector<GenomeRecord> read_pool(const ReadContext& ctx, const pugi::xml_node& root) {
  check_attributes(ctx, root, {"version", "label"});
  const int version = check_version(ctx, root, VersionRule::Required);
  std::vector<GenomeRecord> out;
  for (const pugi::xml_node& g : element_children(ctx, root))
    out.push_back(read_genome_element(ctx, g, VersionRule::Inherited, version));
  return out;
}

// The element name of a symbol as a C string (pugixml's interface), built once.
const char* element_name(Symbol s) {
  static const std::array<std::string, kSymbolCount> names = [] {
    std::array<std::string, kSymbolCount> out;
    for (std::size_t i = 0; i < kSymbolCount; ++i)
      out[i] = symbol_name(static_cast<Symbol>(i));
    return out;
  }();
  return names[static_cast<std::size_t>(s)].c_str();
}

void append_tree(pugi::xml_node holder, const Tree& tree) {
  // Each open element with the number of operands it still waits for.
  struct Open {
    pugi::xml_node node;
    int owed;
  };
  std::vector<Open> open{{holder, 1}};
  for (const Node& n : tree.nodes) {
    Open& top = open.back();
    pugi::xml_node e = top.node.append_child(element_name(n.symbol));
    --top.owed;
    if (n.symbol == Symbol::Constant) e.append_attribute("value") = format_double(n.value).c_str();
    if (arity(n.symbol) > 0)
      open.push_back({e, arity(n.symbol)});
    else
      while (!open.empty() && open.back().owed == 0)
        open.pop_back();
  }
}

}  // namespace

Genome convert_version1_genome(const Genome& v1) {
  Genome out;
  out.lrf = v1.lrf;
  // Version 1's horizontal tree drove the vertical axis: it is today's vertical tree, and it had
  // no ADF. Version 1's vertical tree drove the horizontal axis and read the other tree's value
  // through its ADF: the ADF is replaced by a copy of that tree, which computes the same value.
  out.vertical = v1.horizontal;
  for (const Node& n : v1.vertical.nodes) {
    if (n.symbol == Symbol::Adf)
      out.horizontal.nodes.insert(out.horizontal.nodes.end(), v1.horizontal.nodes.begin(),
                                  v1.horizontal.nodes.end());
    else
      out.horizontal.nodes.push_back(n);
  }
  return out;
}

pugi::xml_node parse_xml_document(pugi::xml_document& doc, std::string_view xml,
                                  const std::string& source) {
  // pugixml would stop at a NUL and could accept a truncated prefix: refuse it outright.
  if (const std::size_t nul = xml.find('\0'); nul != std::string_view::npos)
    throw InputError(
        located(source, line_of_offset(xml, static_cast<std::ptrdiff_t>(nul)),
                "the document contains a NUL byte (snakebot's XML files are UTF-8 text)"));
  const pugi::xml_parse_result r =
      doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!r)
    throw InputError(located(source, line_of_offset(xml, r.offset),
                             std::string("malformed XML: ") + r.description()));
  pugi::xml_node root;
  for (pugi::xml_node c = doc.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (root)
      throw InputError(located(source, line_of_offset(xml, c.offset_debug()),
                               "a second root element " + element(c)));
    root = c;
  }
  if (!root) throw InputError(located(source, 0, "no root element"));
  return root;
}

namespace {

struct StringWriter : pugi::xml_writer {
  std::string out;
  void write(const void* data, std::size_t size) override {
    out.append(static_cast<const char*>(data), size);
  }
};

}  // namespace

std::string xml_document_to_text(pugi::xml_document& doc) {
  if (doc.first_child().type() != pugi::node_declaration) {
    pugi::xml_node decl = doc.prepend_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "UTF-8";
  }
  StringWriter w;
  doc.save(w, "  ", pugi::format_indent, pugi::encoding_utf8);
  return std::move(w.out);
}

long line_of_offset(std::string_view text, std::ptrdiff_t offset) {
  if (offset < 0 || static_cast<std::size_t>(offset) > text.size()) return 0;
  long line = 1;
  for (std::size_t i = 0; i < static_cast<std::size_t>(offset); ++i)
    if (text[i] == '\n') ++line;
  return line;
}

void append_genome(pugi::xml_node parent, const GenomeRecord& record) {
  // Typing holds in every stage (ADF only in the vertical tree); sensing and limits depend on
  // the reader, so the writer lets them pass.
  const GenomeRules writable{Sensing::On, TreeLimits{INT_MAX, SIZE_MAX}};
  if (const auto problem = check_genome(record.genome, writable))
    throw InternalError("cannot write a genome whose " + *problem);
  if ((record.fitness && !std::isfinite(*record.fitness)) ||
      (record.recorded_fitness && !std::isfinite(*record.recorded_fitness)))
    throw InternalError("cannot write a non-finite fitness");

  pugi::xml_node g = parent.append_child("genome");
  g.append_attribute("version") = kGenomeFormatVersion;
  if (record.fitness) g.append_attribute("fitness") = format_double(*record.fitness).c_str();
  if (record.recorded_fitness)
    g.append_attribute("recorded_fitness") = format_double(*record.recorded_fitness).c_str();
  if (!record.label.empty()) g.append_attribute("label") = record.label.c_str();
  pugi::xml_node lrf = g.append_child("lrf");
  const LrfChromosome& c = record.genome.lrf;
  lrf.append_attribute("orientation") = static_cast<unsigned>(c[LrfAllele::Orientation]);
  lrf.append_attribute("range") = static_cast<unsigned>(c[LrfAllele::Range]);
  lrf.append_attribute("threshold") = static_cast<unsigned>(c[LrfAllele::Threshold]);
  append_tree(g.append_child("horizontal"), record.genome.horizontal);
  append_tree(g.append_child("vertical"), record.genome.vertical);
}

void append_genome(pugi::xml_node parent, const Genome& genome) {
  append_genome(parent, GenomeRecord{genome, std::nullopt, {}, std::nullopt});
}

std::string genome_to_xml(const Genome& genome) {
  pugi::xml_document doc;
  append_genome(doc, genome);
  return xml_document_to_text(doc);
}

void append_genomes(pugi::xml_node parent, const std::vector<Genome>& genomes,
                    const std::vector<double>* fitness) {
  if (fitness && fitness->size() != genomes.size())
    throw InternalError("append_genomes: " + std::to_string(fitness->size()) +
                        " fitness values for " + std::to_string(genomes.size()) + " genomes");
  pugi::xml_node pool = parent.append_child("genomes");
  pool.append_attribute("version") = kGenomeFormatVersion;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    GenomeRecord r{genomes[i], std::nullopt, {}, std::nullopt};
    if (fitness) r.fitness = (*fitness)[i];
    append_genome(pool, r);
  }
}

std::string genomes_to_xml(const std::vector<Genome>& genomes, const std::vector<double>* fitness) {
  pugi::xml_document doc;
  append_genomes(doc, genomes, fitness);
  return xml_document_to_text(doc);
}

std::vector<GenomeRecord> genome_records_from_node(const pugi::xml_node& element,
                                                   const std::string& source,
                                                   std::string_view document_text,
                                                   const GenomeRules& rules) {
  const ReadContext ctx{source, document_text, rules};
  if (std::strcmp(element.name(), "genomes") == 0) return read_pool(ctx, element);
  return {read_genome_element(ctx, element, VersionRule::Required)};
}

GenomeRecord genome_record_from_node(const pugi::xml_node& genome_element,
                                     const std::string& source, std::string_view document_text,
                                     const GenomeRules& rules) {
  const ReadContext ctx{source, document_text, rules};
  return read_genome_element(ctx, genome_element, VersionRule::Required);
}

Genome genome_from_node(const pugi::xml_node& genome_element, const std::string& source,
                        std::string_view document_text, const GenomeRules& rules) {
  return genome_record_from_node(genome_element, source, document_text, rules).genome;
}

Genome genome_from_xml(std::string_view xml, const std::string& source, const GenomeRules& rules) {
  pugi::xml_document doc;
  const pugi::xml_node root = parse_xml_document(doc, xml, source);
  const ReadContext ctx{source, xml, rules};
  if (std::strcmp(root.name(), "genome") != 0)
    ctx.fail(root, "the root element is " + element(root) + ", expected <genome>");
  return read_genome_element(ctx, root, VersionRule::Required).genome;
}

std::vector<Genome> genomes_from_xml(std::string_view xml, const std::string& source,
                                     const GenomeRules& rules) {
  pugi::xml_document doc;
  const pugi::xml_node root = parse_xml_document(doc, xml, source);
  const ReadContext ctx{source, xml, rules};
  if (std::strcmp(root.name(), "genomes") != 0)
    ctx.fail(root, "the root element is " + element(root) + ", expected <genomes>");
  std::vector<Genome> out;
  for (GenomeRecord& r : read_pool(ctx, root))
    out.push_back(std::move(r.genome));
  return out;
}

GenomeDocument genome_document_from_xml(std::string_view xml, const std::string& source,
                                        const GenomeRules& rules) {
  pugi::xml_document doc;
  const pugi::xml_node root = parse_xml_document(doc, xml, source);
  const ReadContext ctx{source, xml, rules};
  if (std::strcmp(root.name(), "genomes") == 0)
    return {GenomeDocumentKind::Pool, read_pool(ctx, root)};
  if (std::strcmp(root.name(), "genome") == 0)
    return {GenomeDocumentKind::Genome, {read_genome_element(ctx, root, VersionRule::Required)}};
  ctx.fail(root, "the root element is " + element(root) + ", expected <genome> or <genomes>");
}

std::vector<GenomeRecord> genome_records_from_xml(std::string_view xml, const std::string& source,
                                                  const GenomeRules& rules) {
  return genome_document_from_xml(xml, source, rules).records;
}

Genome read_genome_file(const std::string& path, const GenomeRules& rules) {
  return genome_from_xml(read_text_file(path), path, rules);
}

std::vector<Genome> read_genomes_file(const std::string& path, const GenomeRules& rules) {
  return genomes_from_xml(read_text_file(path), path, rules);
}

std::vector<GenomeRecord> read_genome_records_file(const std::string& path,
                                                   const GenomeRules& rules) {
  return genome_records_from_xml(read_text_file(path), path, rules);
}

GenomeDocument read_genome_document_file(const std::string& path, const GenomeRules& rules) {
  return genome_document_from_xml(read_text_file(path), path, rules);
}

void write_genome_file(const std::string& path, const Genome& genome) {
  write_file_atomically(path, genome_to_xml(genome));
}

void write_genomes_file(const std::string& path, const std::vector<Genome>& genomes,
                        const std::vector<double>* fitness) {
  write_file_atomically(path, genomes_to_xml(genomes, fitness));
}

void write_genome_records_file(const std::string& path, const std::vector<GenomeRecord>& records) {
  pugi::xml_document doc;
  pugi::xml_node pool = doc.append_child("genomes");
  pool.append_attribute("version") = kGenomeFormatVersion;
  for (const GenomeRecord& r : records)
    append_genome(pool, r);
  write_file_atomically(path, xml_document_to_text(doc));
}

}  // namespace snakebot
