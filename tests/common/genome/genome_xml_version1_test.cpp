// Genome XML of format version 1, whose trees are named the other way round: converted to version
// 2 on reading, joint target for joint target, or refused with the reason.
#include "common/genome/genome_xml.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/genome/tree_eval.hpp"
#include "genome_xml_fixture.hpp"
#include "support/random_genome.hpp"

namespace snakebot {
namespace {

using testing::document;
using ::testing::HasSubstr;
using ::testing::StartsWith;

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

}  // namespace
}  // namespace snakebot
