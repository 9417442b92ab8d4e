// Genome XML read and written: the agreed example, the writer's format, bit-identical round trips
// of genomes, pools and records, genomes embedded in a larger document, and the files.
#include "common/genome/genome_xml.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <vector>

#include "common/base/errors.hpp"
#include "genome_xml_fixture.hpp"
#include "support/random_genome.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

using testing::document;
using ::testing::HasSubstr;
using testing::kExample;
using ::testing::StartsWith;

TEST(GenomeXml, ReadsTheAgreedExample) {
  const Genome g = genome_from_xml(kExample, "example");
  EXPECT_EQ(g.lrf.alleles, (std::array<std::uint8_t, 3>{128, 64, 0}));
  const Tree h{{{Symbol::Mul},
                {Symbol::Constant, 0.45},
                {Symbol::Sin},
                {Symbol::Add},
                {Symbol::SegmentId},
                {Symbol::Time}}};
  const Tree v{{{Symbol::Mul}, {Symbol::Constant, 0.5}, {Symbol::Adf}}};
  EXPECT_EQ(g.horizontal, h);
  EXPECT_EQ(g.vertical, v);
}

TEST(GenomeXml, WritesOneElementPerNodeWithVersion) {
  const Genome g = genome_from_xml(kExample, "example");
  const std::string xml = genome_to_xml(g);
  EXPECT_THAT(xml,
              StartsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<genome version=\"2\">"));
  EXPECT_THAT(xml, HasSubstr("<lrf orientation=\"128\" range=\"64\" threshold=\"0\" />"));
  EXPECT_THAT(xml, HasSubstr("<const value=\"0.45\" />"));
  EXPECT_THAT(xml, HasSubstr("<segment_id />"));
}

TEST(GenomeXml, AwkwardConstantsRoundTripBitIdentical) {
  const double ulp_below_two = std::nextafter(2.0, 0.0);
  const std::vector<double> values = {0.1,
                                      1e-300,
                                      ulp_below_two,
                                      2.0 - std::numeric_limits<double>::epsilon(),
                                      5e-324,
                                      std::numeric_limits<double>::min(),
                                      std::numeric_limits<double>::max(),
                                      -std::numeric_limits<double>::max(),
                                      -0.0,
                                      1.0 / 3.0,
                                      0.1 + 0.2,
                                      std::nextafter(0.45, 1.0)};
  for (double v : values) {
    Genome g;
    g.horizontal = Tree{{{Symbol::Constant, v}}};
    g.vertical = Tree{{{Symbol::Mul}, {Symbol::Constant, v}, {Symbol::Adf}}};
    const std::string xml = genome_to_xml(g);
    const Genome back = genome_from_xml(xml, "roundtrip");
    EXPECT_TRUE(testing::bit_identical(g, back)) << format_double(v) << "\n" << xml;
  }
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(1e-300), "1e-300");
  EXPECT_EQ(format_double(ulp_below_two), "1.9999999999999998");
  EXPECT_EQ(format_double(-0.0), "-0");
}

TEST(GenomeXml, RandomGenomesRoundTripBitIdenticalAndTextStable) {
  Rng rng = derive_rng(4, 0, 0, 0, StreamPurpose::Test);
  for (int i = 0; i < 300; ++i) {
    const Genome g = testing::random_genome(rng, 1 + static_cast<int>(i % 12));
    const std::string xml = genome_to_xml(g);
    const Genome back = genome_from_xml(xml, "random", GenomeRules{Sensing::On, {20, 10000}});
    ASSERT_TRUE(testing::bit_identical(g, back)) << xml;
    EXPECT_EQ(genome_to_xml(back), xml);
  }
}

TEST(GenomeXml, PoolRoundTripWithFitnessAndRecords) {
  Rng rng = derive_rng(5, 0, 0, 0, StreamPurpose::Test);
  std::vector<Genome> pool;
  for (int i = 0; i < 7; ++i)
    pool.push_back(testing::random_genome(rng, 6));
  const std::vector<double> fitness = {1.5, 0.1, -2.0, 0.0, 1e-300, 3.25, 7.0};
  const std::string xml = genomes_to_xml(pool, &fitness);
  const std::vector<Genome> back = genomes_from_xml(xml, "pool");
  ASSERT_EQ(back.size(), pool.size());
  for (std::size_t i = 0; i < pool.size(); ++i)
    EXPECT_TRUE(testing::bit_identical(back[i], pool[i]));
  const std::vector<GenomeRecord> records = genome_records_from_xml(xml, "pool");
  ASSERT_EQ(records.size(), pool.size());
  for (std::size_t i = 0; i < pool.size(); ++i) {
    ASSERT_TRUE(records[i].fitness.has_value());
    EXPECT_EQ(*records[i].fitness, fitness[i]);
  }
  EXPECT_TRUE(genomes_from_xml(genomes_to_xml({}), "empty").empty());
}

TEST(GenomeXml, ADocumentSaysWhetherItIsOneGenomeOrAPool) {
  const GenomeDocument one = genome_document_from_xml(kExample, "one");
  EXPECT_EQ(one.kind, GenomeDocumentKind::Genome);
  ASSERT_EQ(one.records.size(), 1u);
  EXPECT_EQ(one.records[0].genome, genome_from_xml(kExample, "example"));
  const Genome g = genome_from_xml(kExample, "example");
  const GenomeDocument pool = genome_document_from_xml(genomes_to_xml({g}), "pool");
  EXPECT_EQ(pool.kind, GenomeDocumentKind::Pool) << "a pool of one is still a pool";
  ASSERT_EQ(pool.records.size(), 1u);
  const GenomeDocument empty = genome_document_from_xml(genomes_to_xml({}), "empty");
  EXPECT_EQ(empty.kind, GenomeDocumentKind::Pool);
  EXPECT_TRUE(empty.records.empty());
  EXPECT_THROW(genome_document_from_xml("<?xml version=\"1.0\"?>\n<genotype/>", "x"), InputError);
}

TEST(GenomeXml, LabelAndFitnessOfARecord) {
  pugi::xml_document doc;
  GenomeRecord r{genome_from_xml(kExample, "example"), 0.75, "a <tricky> & \"quoted\" label", 62.5};
  append_genome(doc, r);
  std::ostringstream text;
  doc.save(text);
  const std::vector<GenomeRecord> back = genome_records_from_xml(text.str(), "record");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].genome, r.genome);
  EXPECT_EQ(back[0].fitness, 0.75);
  EXPECT_EQ(back[0].recorded_fitness, 62.5);
  EXPECT_EQ(back[0].label, r.label);
}

TEST(GenomeXml, EmbeddedGenomeErrorsNameTheLineOfTheWholeDocument) {
  const std::string checkpoint = "<checkpoint generation=\"3\">\n  <population>\n" +
                                 std::string(kExample).substr(39) +
                                 "  </population>\n</checkpoint>\n";
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(checkpoint.c_str()));
  const pugi::xml_node g = doc.child("checkpoint").child("population").child("genome");
  EXPECT_EQ(genome_from_node(g, "ckpt.xml", checkpoint), genome_from_xml(kExample, "example"));

  std::string bad = checkpoint;
  bad.replace(bad.find("<adf/>"), 6, "<tan/>");
  pugi::xml_document bad_doc;
  ASSERT_TRUE(bad_doc.load_string(bad.c_str()));
  const pugi::xml_node bg = bad_doc.child("checkpoint").child("population").child("genome");
  try {
    genome_from_node(bg, "ckpt.xml", bad);
    FAIL() << "accepted <tan/>";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith("ckpt.xml:9: unknown element <tan>"));
  }
}

TEST(GenomeXml, EmbeddedGenomeIgnoresLayoutWhitespaceKeptByTheCallersParse) {
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(kExample,
                              pugi::parse_default | pugi::parse_ws_pcdata | pugi::parse_comments));
  EXPECT_EQ(genome_from_node(doc.child("genome"), "ws", kExample),
            genome_from_xml(kExample, "example"));
}

TEST(GenomeXml, EmbeddedPoolRoundTrip) {
  Rng rng = derive_rng(6, 0, 0, 0, StreamPurpose::Test);
  const std::vector<Genome> pool = {testing::random_genome(rng, 5), testing::random_genome(rng, 5)};
  const std::vector<double> fitness = {0.5, 0.25};
  pugi::xml_document doc;
  pugi::xml_node checkpoint = doc.append_child("checkpoint");
  append_genomes(checkpoint, pool, &fitness);
  std::ostringstream out;
  doc.save(out);
  const std::string text = out.str();
  pugi::xml_document again;
  ASSERT_TRUE(again.load_string(text.c_str()));
  const std::vector<GenomeRecord> back =
      genome_records_from_node(again.child("checkpoint").child("genomes"), "ckpt", text);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < pool.size(); ++i) {
    EXPECT_TRUE(testing::bit_identical(back[i].genome, pool[i]));
    EXPECT_EQ(back[i].fitness, fitness[i]);
  }
}

TEST(GenomeXml, FilesAreWrittenAtomicallyAndRead) {
  const auto dir = testing::fresh_scratch_dir("genome_xml");
  const Genome g = genome_from_xml(kExample, "example");
  const std::string path = (dir / "g.xml").string();
  write_genome_file(path, g);
  write_genome_file(path, g);  // replacing an existing file
  EXPECT_EQ(read_genome_file(path), g);
  write_genomes_file((dir / "pool.xml").string(), {g, g});
  EXPECT_EQ(read_genomes_file((dir / "pool.xml").string()).size(), 2u);
  // Only the two files: no temporary file left behind.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2);
  EXPECT_THROW(write_genome_file((dir / "no" / "such" / "dir.xml").string(), g), RuntimeFailure);
  try {
    read_genome_file((dir / "missing.xml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("missing.xml: cannot open"));
  }
  try {
    read_genome_file(dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a regular file"));
  }
  std::ofstream(dir / "bad.xml") << document("<add><time/></add>");
  try {
    read_genome_file((dir / "bad.xml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith((dir / "bad.xml").string() + ":5: <add> takes 2 operands"));
  }
  std::filesystem::remove_all(dir);
}

TEST(GenomeXml, WriterRefusesWhatItCouldNotReadBack) {
  Genome g = genome_from_xml(kExample, "example");
  Genome adf_in_horizontal = g;
  adf_in_horizontal.horizontal = Tree{{{Symbol::Adf}}};
  EXPECT_THROW(genome_to_xml(adf_in_horizontal), InternalError);
  Genome incomplete = g;
  incomplete.vertical = Tree{{{Symbol::Add}, {Symbol::Time}}};
  EXPECT_THROW(genome_to_xml(incomplete), InternalError);
  Genome nan_constant = g;
  nan_constant.horizontal = Tree{{{Symbol::Constant, std::nan("")}}};
  EXPECT_THROW(genome_to_xml(nan_constant), InternalError);
  const std::vector<double> bad_fitness = {std::numeric_limits<double>::infinity()};
  EXPECT_THROW(genomes_to_xml({g}, &bad_fitness), InternalError);
  const std::vector<double> too_few = {};
  EXPECT_THROW(genomes_to_xml({g}, &too_few), InternalError);
}

}  // namespace
}  // namespace snakebot
