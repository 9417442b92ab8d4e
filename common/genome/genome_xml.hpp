// The genome's one file and wire form: XML, one element per node (docs/formats.md "Genome format",
// schema configs/schema/genome.xsd). Writing is exact: constants are the shortest decimal that
// reads back bit-identical. Reading checks the whole grammar (common/genome/genome_rules.hpp) and
// throws snakebot::InputError("source:line: what is wrong") on any violation or malformed XML.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "common/base/parse_number.hpp"  // format_double, used with genome text
#include "common/genome/genome.hpp"
#include "common/genome/genome_rules.hpp"

namespace snakebot {

// The version this code writes. Version 2 names the trees after the actuators' axes as the paper
// does (horizontal tree = horizontal axis, turning in the vertical plane; ADF in the vertical tree
// = the horizontal tree's value). Version 1 had them the other way round: a sensorless version-1
// genome is converted on reading (convert_version1_genome), one that uses the LRF is refused.
inline constexpr int kGenomeFormatVersion = 2;
inline constexpr int kGenomeFormatVersion1 = 1;

// A version-1 genome in version 2's naming, with the same gait: the trees swap roles and the
// ADF of version 1's vertical tree is replaced by a copy of version 1's horizontal tree. Exact
// (the same joint targets, bit for bit) for genomes without the LRF terminal. Does not check
// limits.
Genome convert_version1_genome(const Genome& v1);

// A genome with the informational attributes of its <genome> element.
struct GenomeRecord {
  Genome genome;
  std::optional<double> fitness;  // attribute fitness (finite), if present
  std::string label;              // attribute label, "" if absent
  // attribute recorded_fitness (finite), if present: a pool genome's fitness as its evolution
  // scored it, where `fitness` is the re-run that ranked it into the pool
  std::optional<double> recorded_fitness;
};

// A whole <genome version="2"> document.
std::string genome_to_xml(const Genome& genome);
// A whole <genomes version="2"> document, one <genome> per genome, each with fitness[i] if given.
std::string genomes_to_xml(const std::vector<Genome>& genomes,
                           const std::vector<double>* fitness = nullptr);

// Parses a <genome> document; `source` names it in errors (a file name or "message from rank 3").
Genome genome_from_xml(std::string_view xml, const std::string& source,
                       const GenomeRules& rules = {});
// Parses a <genomes> document (a pool or population), in file order.
std::vector<Genome> genomes_from_xml(std::string_view xml, const std::string& source,
                                     const GenomeRules& rules = {});
// Parses either document kind into records (one record for a <genome> document).
std::vector<GenomeRecord> genome_records_from_xml(std::string_view xml, const std::string& source,
                                                  const GenomeRules& rules = {});

// Which document a genome file holds: one <genome>, or a <genomes> pool or population.
enum class GenomeDocumentKind : std::uint8_t { Genome, Pool };
struct GenomeDocument {
  GenomeDocumentKind kind = GenomeDocumentKind::Genome;
  std::vector<GenomeRecord> records;  // in file order; one for a <genome> document
};
// Parses either document kind, saying which it was.
GenomeDocument genome_document_from_xml(std::string_view xml, const std::string& source,
                                        const GenomeRules& rules = {});

// File forms of the above. Read errors name the file; a missing file is an InputError.
Genome read_genome_file(const std::string& path, const GenomeRules& rules = {});
std::vector<Genome> read_genomes_file(const std::string& path, const GenomeRules& rules = {});
std::vector<GenomeRecord> read_genome_records_file(const std::string& path,
                                                   const GenomeRules& rules = {});
GenomeDocument read_genome_document_file(const std::string& path, const GenomeRules& rules = {});
// Atomic writes (temporary file in the same folder, then rename); RuntimeFailure if impossible.
void write_genome_file(const std::string& path, const Genome& genome);
void write_genomes_file(const std::string& path, const std::vector<Genome>& genomes,
                        const std::vector<double>* fitness = nullptr);
// A <genomes> document of whole records (fitness, recorded fitness and label where set).
void write_genome_records_file(const std::string& path, const std::vector<GenomeRecord>& records);

// Embedding in other XML documents (checkpoints): appends <genome version="2"> to `parent`.
// InternalError for a genome that XML cannot represent (incomplete tree, unknown
// symbol, non-finite constant, non-finite fitness).
void append_genome(pugi::xml_node parent, const Genome& genome);
void append_genome(pugi::xml_node parent, const GenomeRecord& record);
// Reads a <genome> element of a document parsed from `document_text` (for line numbers; pass ""
// if unknown). The element must carry version="2" (a sensorless version 1 is converted).
Genome genome_from_node(const pugi::xml_node& genome_element, const std::string& source,
                        std::string_view document_text, const GenomeRules& rules = {});
GenomeRecord genome_record_from_node(const pugi::xml_node& genome_element,
                                     const std::string& source, std::string_view document_text,
                                     const GenomeRules& rules = {});
// Appends <genomes version="2"> with the genomes (each with fitness[i] if given) to `parent`.
void append_genomes(pugi::xml_node parent, const std::vector<Genome>& genomes,
                    const std::vector<double>* fitness = nullptr);
// Reads a <genomes> element (all its genomes) or a <genome> element (one record).
std::vector<GenomeRecord> genome_records_from_node(const pugi::xml_node& element,
                                                   const std::string& source,
                                                   std::string_view document_text,
                                                   const GenomeRules& rules = {});

// Parses `xml` into `doc` and returns its one root element: the parse every snakebot XML
// document gets (a NUL byte, malformed XML, no or two root elements are InputErrors
// "source:line: what").
pugi::xml_node parse_xml_document(pugi::xml_document& doc, std::string_view xml,
                                  const std::string& source);
// `doc` as the text of a file: an XML declaration (1.0, UTF-8) first, then the elements
// indented by two spaces.
std::string xml_document_to_text(pugi::xml_document& doc);

// Line number (1-based) of byte `offset` in `text`; 0 if the offset is outside it.
long line_of_offset(std::string_view text, std::ptrdiff_t offset);

}  // namespace snakebot
