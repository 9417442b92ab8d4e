// The W3C schema configs/schema/genome.xsd against the shipped genomes and the writer's output,
// with xmllint (Debian package libxml2-utils, installed by scripts/install-deps.sh).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/genome/genome_xml.hpp"
#include "support/random_genome.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

const std::string kSchema = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/schema/genome.xsd";

bool have_xmllint() {
  return std::system("xmllint --version >/dev/null 2>&1") == 0;
}

// Whether xmllint finds `file` valid against the schema.
bool valid(const std::string& file) {
  const std::string command =
      "xmllint --noout --schema " + kSchema + " " + file + " >/dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

class GenomeSchema : public testing::ScratchDirTest {
 protected:
  void SetUp() override {
    if (!have_xmllint()) GTEST_SKIP() << "xmllint not installed (apt package libxml2-utils)";
    testing::ScratchDirTest::SetUp();
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(GenomeSchema, ShippedGenomesAreValidAndReadable) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes")) {
    if (entry.path().extension() != ".xml") continue;
    ++count;
    EXPECT_TRUE(valid(entry.path().string())) << entry.path();
    EXPECT_NO_THROW(read_genome_records_file(entry.path().string())) << entry.path();
  }
  EXPECT_GE(count, 3);
}

TEST_F(GenomeSchema, WriterOutputIsValid) {
  Rng rng = derive_rng(21, 0, 0, 0, StreamPurpose::Test);
  std::vector<Genome> pool;
  for (int i = 0; i < 20; ++i)
    pool.push_back(testing::random_genome(rng, 7));
  EXPECT_TRUE(valid(write("one.xml", genome_to_xml(pool.front()))));
  const std::vector<double> fitness(pool.size(), 0.1);
  EXPECT_TRUE(valid(write("pool.xml", genomes_to_xml(pool, &fitness))));
}

TEST_F(GenomeSchema, SchemaRejectsWhatTheReaderRejects) {
  const std::string lrf = R"(<lrf orientation="1" range="2" threshold="3"/>)";
  const auto genome = [&](const std::string& h, const std::string& v) {
    return "<genome version=\"2\">" + lrf + "<horizontal>" + h + "</horizontal><vertical>" + v +
           "</vertical></genome>";
  };
  EXPECT_TRUE(valid(write("ok.xml", genome("<pi/>", "<adf/>"))));
  EXPECT_FALSE(valid(write("adf.xml", genome("<adf/>", "<pi/>"))));
  EXPECT_FALSE(valid(write("arity.xml", genome("<add><pi/></add>", "<pi/>"))));
  EXPECT_FALSE(valid(write("nan.xml", genome("<const value=\"nan\"/>", "<pi/>"))));
  EXPECT_FALSE(valid(write("plus.xml", genome("<const value=\"+1\"/>", "<pi/>"))));
  EXPECT_FALSE(valid(write("allele.xml",
                           "<genome version=\"2\"><lrf orientation=\"256\" range=\"2\" "
                           "threshold=\"3\"/><horizontal><pi/></horizontal><vertical>"
                           "<pi/></vertical></genome>")));
  EXPECT_FALSE(valid(write("version.xml", "<genome version=\"3\">" + lrf +
                                              "<horizontal><pi/></horizontal><vertical><pi/>"
                                              "</vertical></genome>")));
  EXPECT_FALSE(valid(write("order.xml", "<genome version=\"2\"><horizontal><pi/></horizontal>" +
                                            lrf + "<vertical><pi/></vertical></genome>")));
}

}  // namespace
}  // namespace snakebot
