#include "common/genome/genome_xml.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/base/errors.hpp"
#include "common/genome/tree_eval.hpp"
#include "support/random_genome.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr const char* kExample = R"(<?xml version="1.0" encoding="UTF-8"?>
<genome version="2">
  <lrf orientation="128" range="64" threshold="0"/>   <!-- three 8-bit alleles -->
  <horizontal>
    <mul><const value="0.45"/><sin><add><segment_id/><time/></add></sin></mul>
  </horizontal>
  <vertical>
    <mul><const value="0.5"/><adf/></mul>
  </vertical>
</genome>
)";

// A document with one line per part, so that errors have known lines: the root on line 2, <lrf>
// on 3, the horizontal expression on 5, the vertical one on 8.
std::string document(const std::string& horizontal = "<time/>",
                     const std::string& vertical = "<adf/>",
                     const std::string& lrf = R"(<lrf orientation="1" range="2" threshold="3"/>)",
                     const std::string& root_attributes = R"(version="2")") {
  return "<?xml version=\"1.0\"?>\n<genome " + root_attributes + ">\n  " + lrf +
         "\n  <horizontal>\n    " + horizontal + "\n  </horizontal>\n  <vertical>\n    " +
         vertical + "\n  </vertical>\n</genome>\n";
}

// The message of the InputError that reading `xml` throws ("" if it does not throw).
std::string read_error(const std::string& xml, const GenomeRules& rules = {}) {
  try {
    genome_from_xml(xml, "g.xml", rules);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_READ_ERROR(xml, line, what)                                             \
  do {                                                                                 \
    const std::string message = read_error(xml);                                       \
    EXPECT_THAT(message, StartsWith("g.xml:" + std::to_string(line) + ": ")) << (xml); \
    EXPECT_THAT(message, HasSubstr(what));                                             \
  } while (0)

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

// ---- one test per rule: the message names the line and what is wrong ----

TEST(GenomeXmlRules, ValidDocumentOfTheHelperReads) {
  EXPECT_EQ(read_error(document()), "");
}

TEST(GenomeXmlRules, UnknownElement) {
  EXPECT_READ_ERROR(document("<tan><time/></tan>"), 5, "unknown element <tan> in the horizontal");
  EXPECT_READ_ERROR(document("<time/>", "<add><pi/><x:adf/></add>"), 8, "unknown element <x:adf>");
}

TEST(GenomeXmlRules, Arity) {
  EXPECT_READ_ERROR(document("<add><time/></add>"), 5, "<add> takes 2 operands, it has 1");
  EXPECT_READ_ERROR(document("<div><time/><pi/><pi/></div>"), 5,
                    "<div> takes 2 operands, it has 3");
  EXPECT_READ_ERROR(document("<sin><time/><pi/></sin>"), 5, "<sin> takes 1 operand, it has 2");
  EXPECT_READ_ERROR(document("<cos/>"), 5, "<cos> takes 1 operand, it has 0");
  EXPECT_READ_ERROR(document("<time><pi/></time>"), 5, "<time> takes 0 operands, it has 1");
  EXPECT_READ_ERROR(document("<time/>", "<const value=\"1\"><pi/></const>"), 8,
                    "<const> takes 0 operands");
}

TEST(GenomeXmlRules, AdfOnlyInTheVerticalTree) {
  EXPECT_READ_ERROR(document("<sub><time/><adf/></sub>"), 5,
                    "<adf/> is allowed only in the vertical tree");
  EXPECT_EQ(read_error(document("<time/>", "<sub><time/><adf/></sub>")), "");
}

TEST(GenomeXmlRules, LrfTerminalOnlyWhereSensingIsOn) {
  const std::string xml = document("<mul><lrf/><pi/></mul>", "<lrf/>");
  EXPECT_EQ(read_error(xml, GenomeRules{Sensing::On, {}}), "");
  const std::string message = read_error(xml, GenomeRules{Sensing::Off, {}});
  EXPECT_THAT(message, StartsWith("g.xml:5: <lrf/> (the LRF terminal) is not allowed"));
  EXPECT_THAT(message, HasSubstr("sensing is off"));
  EXPECT_THAT(read_error(document("<time/>", "<lrf/>"), GenomeRules{Sensing::Off, {}}),
              StartsWith("g.xml:8: "));
}

TEST(GenomeXmlRules, Constants) {
  EXPECT_READ_ERROR(document("<const/>"), 5, "<const> misses the attribute value");
  EXPECT_READ_ERROR(document("<const value=\"abc\"/>"), 5, "value=\"abc\" is not a decimal number");
  EXPECT_READ_ERROR(document("<const value=\"0.5x\"/>"), 5, "value=\"0.5x\" is not a decimal");
  EXPECT_READ_ERROR(document("<const value=\"1e\"/>"), 5, "is not a decimal number");
  EXPECT_READ_ERROR(document("<const value=\"+1\"/>"), 5, "is not a decimal number");
  EXPECT_READ_ERROR(document("<const value=\" 1\"/>"), 5, "is not a decimal number");
  EXPECT_READ_ERROR(document("<const value=\"\"/>"), 5, "is not a decimal number");
  EXPECT_READ_ERROR(document("<const value=\"0x10\"/>"), 5, "is not a decimal number");
  EXPECT_READ_ERROR(document("<const value=\"1e400\"/>"), 5, "is out of the range of a double");
  EXPECT_READ_ERROR(document("<const value=\"1e-400\"/>"), 5, "is out of the range of a double");
  EXPECT_READ_ERROR(document("<const value=\"nan\"/>"), 5, "value=\"nan\" is not finite");
  EXPECT_READ_ERROR(document("<const value=\"-inf\"/>"), 5, "value=\"-inf\" is not finite");
  EXPECT_READ_ERROR(document("<const value=\"1\" scale=\"2\"/>"), 5,
                    "<const> has an unexpected attribute scale (allowed: value)");
  EXPECT_READ_ERROR(document("<const value=\"1\" value=\"2\"/>"), 5,
                    "<const> has attribute value twice");
}

TEST(GenomeXmlRules, AttributesOnOtherNodes) {
  EXPECT_READ_ERROR(document("<sin weight=\"2\"><pi/></sin>"), 5,
                    "<sin> has an unexpected attribute weight (it takes none)");
  EXPECT_READ_ERROR(document("<pi value=\"3\"/>"), 5, "<pi> has an unexpected attribute value");
}

TEST(GenomeXmlRules, TextInsideElements) {
  EXPECT_READ_ERROR(document("<add><time/>1<pi/></add>"), 5, "unexpected text \"1\" inside <add>");
  EXPECT_READ_ERROR(document("<add><time/><![CDATA[x]]><pi/></add>"), 5,
                    "unexpected text \"x\" inside <add>");
}

TEST(GenomeXmlRules, DepthLimit) {
  // The default limit's levels are allowed, one more is not; the error names the line of the
  // level past the limit.
  const int limit = TreeLimits{}.max_depth;
  std::string deep;
  for (int i = 0; i < limit - 1; ++i)
    deep += "<sin>";
  std::string ok_closed = deep + "<time/>";
  for (int i = 0; i < limit - 1; ++i)
    ok_closed += "</sin>";
  EXPECT_EQ(read_error(document(ok_closed)), "");
  std::string too_deep = deep + "<sin>\n<time/></sin>";
  for (int i = 0; i < limit - 1; ++i)
    too_deep += "</sin>";
  EXPECT_READ_ERROR(document(too_deep), 6,
                    "the horizontal tree is deeper than the limit of " + std::to_string(limit));
  GenomeRules shallow;
  shallow.limits.max_depth = 3;
  EXPECT_THAT(read_error(document("<time/>", "<sin><cos><sin><adf/></sin></cos></sin>"), shallow),
              StartsWith("g.xml:8: the vertical tree is deeper than the limit of 3 levels"));
}

TEST(GenomeXmlRules, SizeLimit) {
  GenomeRules small;
  small.limits.max_size = 4;
  EXPECT_EQ(read_error(document("<add><time/><sin><pi/></sin></add>"), small), "");
  EXPECT_THAT(read_error(document("<add><time/><sub><pi/>\n<pi/></sub></add>"), small),
              StartsWith("g.xml:6: the horizontal tree has more than the limit of 4 nodes"));
}

TEST(GenomeXmlRules, HostileNestingIsRejectedWithoutExhaustingTheStack) {
  std::string deep;
  for (int i = 0; i < 200000; ++i)
    deep += "<sin>";
  deep += "<time/>";
  for (int i = 0; i < 200000; ++i)
    deep += "</sin>";
  EXPECT_READ_ERROR(document(deep), 5,
                    "deeper than the limit of " + std::to_string(TreeLimits{}.max_depth));
  GenomeRules unlimited;
  unlimited.limits = TreeLimits{1 << 30, std::size_t{1} << 30};
  EXPECT_EQ(read_error(document(deep), unlimited), "");
}

TEST(GenomeXmlRules, Version) {
  EXPECT_READ_ERROR(
      document("<time/>", "<adf/>", R"(<lrf orientation="1" range="2" threshold="3"/>)", ""), 2,
      "<genome> misses the attribute version");
  EXPECT_READ_ERROR(document("<time/>", "<adf/>",
                             R"(<lrf orientation="1" range="2" threshold="3"/>)", "version=\"3\""),
                    2,
                    "unsupported genome format version 3 (this snakebot reads version 2, and "
                    "converts sensorless genomes of version 1)");
  EXPECT_READ_ERROR(
      document("<time/>", "<adf/>", R"(<lrf orientation="1" range="2" threshold="3"/>)",
               "version=\"one\""),
      2, "version=\"one\" is not an integer");
}

// Version 1 named the trees the other way round: its horizontal tree drove the vertical axis
// and its vertical tree (the one with the ADF) the horizontal axis.
constexpr const char* kVersion1Sidewinder = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<genome version="1" label="sidewinder (Eq. 1, vertical via ADF)">
  <lrf orientation="128" range="0" threshold="0"/>
  <horizontal>
    <mul>
      <const value="0.5"/>
      <sin><add><add><segment_id/><time/></add><const value="0"/></add></sin>
    </mul>
  </horizontal>
  <vertical>
    <sub>
      <mul><const value="-0.2656"/><adf/></mul>
      <mul>
        <const value="0.3238"/>
        <cos><add><add><segment_id/><time/></add><const value="0"/></add></cos>
      </mul>
    </sub>
  </vertical>
</genome>
)xml";

TEST(GenomeXmlVersion1, TheShippedSidewinderIsItsVersion1FileConverted) {
  const Genome converted = genome_from_xml(kVersion1Sidewinder, "v1.xml");
  const Genome shipped =
      read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/sidewinder.xml");
  EXPECT_EQ(converted, shipped);
  EXPECT_FALSE(converted.horizontal.contains(Symbol::Adf));
}

// The joint targets of the converted genome are those of the version-1 genome, bit for bit: the
// axis version 1 called horizontal gets today's vertical tree, and the other axis today's
// horizontal tree, which computes what version 1's vertical tree computed with its ADF.
TEST(GenomeXmlVersion1, ConversionKeepsEveryJointTargetBitForBit) {
  Rng rng(41);
  for (int k = 0; k < 200; ++k) {
    const Genome v1 = testing::random_genome(rng, 6, Sensing::Off);
    const Genome v2 = convert_version1_genome(v1);
    EXPECT_FALSE(v2.horizontal.contains(Symbol::Adf));
    for (double t : {0.0, 1.3, 9.7}) {
      TerminalInputs in;
      in.time = t;
      for (int s = 0; s < kSegmentCount; ++s)
        in.segment_id[s] = 0.55 * s;
      in.lrf.setZero();
      in.adf.setZero();
      const SegmentValues v1_axis1 = evaluate(v1.horizontal, in);  // version 1: ADF = this
      in.adf = v1_axis1;
      const SegmentValues v1_axis2 = evaluate(v1.vertical, in);
      in.adf.setZero();
      const SegmentValues v2_h = evaluate(v2.horizontal, in);  // axis 2 today
      in.adf = v2_h;
      const SegmentValues v2_v = evaluate(v2.vertical, in);  // axis 1 today
      for (int s = 0; s < kSegmentCount; ++s) {
        const auto same = [](double a, double b) {
          return a == b || (std::isnan(a) && std::isnan(b));
        };
        ASSERT_TRUE(same(v2_v[s], v1_axis1[s])) << k;
        ASSERT_TRUE(same(v2_h[s], v1_axis2[s])) << k;
      }
    }
  }
}

TEST(GenomeXmlVersion1, PoolsAreConvertedGenomeByGenome) {
  const std::string pool = std::string("<genomes version=\"1\">") +
                           std::string(kVersion1Sidewinder).substr(39) + "</genomes>";
  const std::vector<Genome> g = genomes_from_xml(pool, "pool.xml");
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0], genome_from_xml(kVersion1Sidewinder, "v1.xml"));
}

TEST(GenomeXmlVersion1, ASensingVersion1GenomeIsRefusedNotMisread) {
  const std::string xml =
      document("<add><time/><lrf/></add>", "<adf/>",
               R"(<lrf orientation="1" range="2" threshold="3"/>)", "version=\"1\"");
  EXPECT_READ_ERROR(xml, 2, "version-1 genome uses the LRF terminal");
  EXPECT_READ_ERROR(xml, 2, "only sensorless version-1 genomes are converted");
}

TEST(GenomeXmlVersion1, AConversionBeyondTheLimitsIsRefusedWithTheReason) {
  // Version 1's vertical tree with many ADFs, each replaced by the horizontal tree: too large.
  std::string many_adf = "<adf/>";
  for (int k = 0; k < 7; ++k)
    many_adf = "<add>" + many_adf + many_adf + "</add>";
  std::string big = "<time/>";
  for (int k = 0; k < 6; ++k)
    big = "<add>" + big + big + "</add>";
  const std::string xml =
      document(big, many_adf, R"(<lrf orientation="1" range="2" threshold="3"/>)", "version=\"1\"");
  EXPECT_READ_ERROR(xml, 2, "converted to version 2");
  EXPECT_READ_ERROR(xml, 2, "nodes");
}

TEST(GenomeXmlVersion1, WritingAlwaysWritesVersion2) {
  const Genome g = genome_from_xml(kVersion1Sidewinder, "v1.xml");
  EXPECT_THAT(genome_to_xml(g), HasSubstr("<genome version=\"2\">"));
  EXPECT_EQ(genome_from_xml(genome_to_xml(g), "again.xml"), g);
}

TEST(GenomeXmlRules, RootAttributes) {
  const std::string lrf = R"(<lrf orientation="1" range="2" threshold="3"/>)";
  EXPECT_EQ(
      read_error(document("<time/>", "<adf/>", lrf, R"(version="2" fitness="-3.5" label="x")")),
      "");
  EXPECT_READ_ERROR(document("<time/>", "<adf/>", lrf, R"(version="2" colour="red")"), 2,
                    "<genome> has an unexpected attribute colour (allowed: version, fitness, "
                    "label, recorded_fitness)");
  EXPECT_READ_ERROR(document("<time/>", "<adf/>", lrf, R"(version="2" fitness="good")"), 2,
                    "<genome> attribute fitness=\"good\" is not a decimal number");
  EXPECT_READ_ERROR(document("<time/>", "<adf/>", lrf, R"(version="2" fitness="inf")"), 2,
                    "is not finite");
}

TEST(GenomeXmlRules, Alleles) {
  EXPECT_READ_ERROR(document("<time/>", "<adf/>", R"(<lrf orientation="1" range="2"/>)"), 3,
                    "<lrf> misses the attribute threshold");
  EXPECT_READ_ERROR(
      document("<time/>", "<adf/>", R"(<lrf orientation="256" range="2" threshold="3"/>)"), 3,
      "<lrf> attribute orientation=\"256\" is not an allele (an integer 0..255)");
  EXPECT_READ_ERROR(
      document("<time/>", "<adf/>", R"(<lrf orientation="1" range="-1" threshold="3"/>)"), 3,
      "range=\"-1\" is not an allele");
  EXPECT_READ_ERROR(
      document("<time/>", "<adf/>", R"(<lrf orientation="1" range="2" threshold="3.0"/>)"), 3,
      "threshold=\"3.0\" is not an allele");
  EXPECT_READ_ERROR(
      document("<time/>", "<adf/>", R"(<lrf orientation="1" range=" 2" threshold="3"/>)"), 3,
      "range=\" 2\" is not an allele");
  EXPECT_READ_ERROR(
      document("<time/>", "<adf/>", R"(<lrf orientation="1" range="2" threshold="3" gain="4"/>)"),
      3, "<lrf> has an unexpected attribute gain");
  EXPECT_READ_ERROR(
      document("<time/>", "<adf/>", R"(<lrf orientation="1" range="2" threshold="3"><pi/></lrf>)"),
      3, "<lrf> (the LRF chromosome) takes no elements");
  EXPECT_EQ(read_error(document("<time/>", "<adf/>",
                                R"(<lrf orientation="0" range="255" threshold="007"/>)")),
            "");
}

TEST(GenomeXmlRules, ExactlyOneLrfHorizontalVerticalInOrder) {
  const std::string lrf = R"(<lrf orientation="1" range="2" threshold="3"/>)";
  EXPECT_READ_ERROR(
      "<genome version=\"2\">\n" + lrf + "\n<horizontal><pi/></horizontal>\n</genome>", 1,
      "<genome> misses <vertical>");
  EXPECT_READ_ERROR("<genome version=\"2\">\n" + lrf + "\n" + lrf +
                        "\n<horizontal><pi/></horizontal><vertical><pi/></vertical></genome>",
                    3, "expected <horizontal> as element 2 of <genome>, found <lrf>");
  EXPECT_READ_ERROR("<genome version=\"2\">\n<horizontal><pi/></horizontal>\n" + lrf +
                        "<vertical><pi/></vertical></genome>",
                    2, "expected <lrf> as element 1 of <genome>, found <horizontal>");
  EXPECT_READ_ERROR("<genome version=\"2\">\n" + lrf +
                        "<horizontal><pi/></horizontal><vertical><pi/></vertical>\n"
                        "<vertical><pi/></vertical></genome>",
                    3, "unexpected element <vertical> after <vertical> in <genome>");
  EXPECT_READ_ERROR("<genome version=\"2\"/>", 1, "<genome> misses <lrf>");
}

TEST(GenomeXmlRules, TreeHolderHoldsExactlyOneExpression) {
  EXPECT_READ_ERROR(document("<time/><pi/>"), 4,
                    "<horizontal> must hold exactly one expression, it holds 2");
  EXPECT_READ_ERROR(document(""), 4, "<horizontal> must hold exactly one expression, it holds 0");
  EXPECT_READ_ERROR(document("<time/>", "42"), 8, "unexpected text \"42\" inside <vertical>");
}

TEST(GenomeXmlRules, RootElement) {
  EXPECT_READ_ERROR("<?xml version=\"1.0\"?>\n<genotype version=\"2\"/>", 2,
                    "the root element is <genotype>, expected <genome>");
  EXPECT_READ_ERROR(document() + "<genome version=\"2\"/>\n", 11, "a second root element <genome>");
  EXPECT_THAT(read_error(""), StartsWith("g.xml:1: malformed XML: No document element found"));
}

TEST(GenomeXmlRules, MalformedXmlNamesTheLine) {
  EXPECT_READ_ERROR(document("<add><time/><pi/></mul>"), 5,
                    "malformed XML: Start-end tags mismatch");
  EXPECT_READ_ERROR(document("<const value=0.5/>"), 5, "malformed XML");
  EXPECT_READ_ERROR(std::string("<genome version=\"2\">\n\n<lrf orientation=\"1\"\0", 44), 3,
                    "contains a NUL byte");
  // Windows line ends count as one line each.
  std::string crlf = document("<add><time/></add>");
  for (std::size_t p = crlf.find('\n'); p != std::string::npos; p = crlf.find('\n', p + 2))
    crlf.replace(p, 1, "\r\n");
  EXPECT_READ_ERROR(crlf, 5, "<add> takes 2 operands");
}

TEST(GenomeXmlRules, EveryTruncationOfAValidDocumentIsRejected) {
  const std::string xml = genome_to_xml(genome_from_xml(kExample, "example"));
  const std::size_t complete = xml.rfind("</genome>") + std::string("</genome>").size();
  for (std::size_t n = 0; n < complete; ++n) {
    const std::string message = read_error(xml.substr(0, n));
    EXPECT_THAT(message, StartsWith("g.xml")) << "prefix of " << n << " bytes was accepted";
  }
  EXPECT_EQ(read_error(xml.substr(0, complete)), "");
}

TEST(GenomeXmlRules, EveryTruncationOfAPoolIsRejected) {
  Rng rng = derive_rng(8, 0, 0, 0, StreamPurpose::Test);
  const std::string xml =
      genomes_to_xml({testing::random_genome(rng, 3), testing::random_genome(rng, 3)});
  const std::size_t complete = xml.rfind("</genomes>") + std::string("</genomes>").size();
  for (std::size_t n = 0; n < complete; ++n)
    EXPECT_THROW(genomes_from_xml(xml.substr(0, n), "p.xml"), InputError) << n << " bytes";
  EXPECT_EQ(genomes_from_xml(xml.substr(0, complete), "p.xml").size(), 2u);
}

TEST(GenomeXmlRules, PoolDocuments) {
  const std::string genome =
      R"(<genome><lrf orientation="1" range="2" threshold="3"/>)"
      R"(<horizontal><pi/></horizontal><vertical><adf/></vertical></genome>)";
  const auto pool_error = [](const std::string& xml) {
    try {
      genomes_from_xml(xml, "p.xml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(pool_error("<genomes version=\"2\">\n" + genome + "\n" + genome + "</genomes>"), "");
  EXPECT_EQ(
      genomes_from_xml("<genomes version=\"2\">" + genome + genome + "</genomes>", "p").size(), 2u);
  EXPECT_THAT(pool_error("<genomes>" + genome + "</genomes>"),
              StartsWith("p.xml:1: <genomes> misses the attribute version"));
  EXPECT_THAT(pool_error("<genomes version=\"2\">\n<population/></genomes>"),
              StartsWith("p.xml:2: expected <genome>, found <population>"));
  EXPECT_THAT(pool_error(kExample),
              StartsWith("p.xml:2: the root element is <genome>, expected <genomes>"));
  std::string wrong_inner = "<genomes version=\"2\">\n" + genome + "\n" + genome + "</genomes>";
  wrong_inner.replace(wrong_inner.rfind("<genome>"), 8, "<genome version=\"3\">");
  EXPECT_THAT(pool_error(wrong_inner), StartsWith("p.xml:3: unsupported genome format version 3"));
  // A standalone genome must carry its version; in a pool it inherits it.
  EXPECT_THAT(read_error(genome), StartsWith("g.xml:1: <genome> misses the attribute version"));
}

}  // namespace
}  // namespace snakebot
