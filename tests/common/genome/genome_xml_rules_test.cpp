// Genome XML that breaks a rule of the format is refused, one test per rule: the message names the
// line and what is wrong (unknown elements, arities, attributes, limits, versions, malformed or
// truncated XML, pools).
#include "common/genome/genome_xml.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/base/errors.hpp"
#include "common/genome/genome_rules.hpp"
#include "genome_xml_fixture.hpp"
#include "support/random_genome.hpp"

namespace snakebot {
namespace {

using testing::document;
using ::testing::HasSubstr;
using testing::kExample;
using testing::read_error;
using ::testing::StartsWith;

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
