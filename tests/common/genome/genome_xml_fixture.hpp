// Genome documents for the tests of common/genome/genome_xml
// (tests/common/genome/genome_xml*_test.cpp): the agreed example, a document with known lines for
// each part, and the error reading one gives.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/base/errors.hpp"
#include "common/genome/genome_rules.hpp"
#include "common/genome/genome_xml.hpp"

namespace snakebot::testing {

// The genome of the format's agreed example.
inline constexpr const char* kExample = R"(<?xml version="1.0" encoding="UTF-8"?>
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
inline std::string document(
    const std::string& horizontal = "<time/>", const std::string& vertical = "<adf/>",
    const std::string& lrf = R"(<lrf orientation="1" range="2" threshold="3"/>)",
    const std::string& root_attributes = R"(version="2")") {
  return "<?xml version=\"1.0\"?>\n<genome " + root_attributes + ">\n  " + lrf +
         "\n  <horizontal>\n    " + horizontal + "\n  </horizontal>\n  <vertical>\n    " +
         vertical + "\n  </vertical>\n</genome>\n";
}

// The message of the InputError that reading `xml` throws ("" if it does not throw).
inline std::string read_error(const std::string& xml, const GenomeRules& rules = {}) {
  try {
    genome_from_xml(xml, "g.xml", rules);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace snakebot::testing

// Expects reading `xml` to fail with a message that names line `line` of g.xml and holds `what`.
#define EXPECT_READ_ERROR(xml, line, what)                                                        \
  do {                                                                                            \
    const std::string message = ::snakebot::testing::read_error(xml);                             \
    EXPECT_THAT(message, ::testing::StartsWith("g.xml:" + std::to_string(line) + ": ")) << (xml); \
    EXPECT_THAT(message, ::testing::HasSubstr(what));                                             \
  } while (0)
