#include "common/base/suggest.hpp"

#include <gtest/gtest.h>

namespace snakebot {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("populaton_size", "population_size"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("confg", "config"), 1u);
}

TEST(ClosestName, SuggestsOnlyLikelyMisspellings) {
  const std::vector<std::string> keys = {"population_size", "tournament_size", "max_depth"};
  EXPECT_EQ(closest_name("populaton_size", keys), "population_size");
  EXPECT_EQ(closest_name("max_dpeth", keys), "max_depth");
  EXPECT_FALSE(closest_name("seed", keys).has_value());
  EXPECT_FALSE(closest_name("x", {"y"}).has_value());
  EXPECT_EQ(closest_name("sed", {"seed", "set"}), "seed");
  EXPECT_FALSE(closest_name("anything", {}).has_value());
}

}  // namespace
}  // namespace snakebot
