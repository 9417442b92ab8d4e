#include "common/trial/trial_result.hpp"

#include <gtest/gtest.h>

namespace snakebot {
namespace {

TEST(TrialResult, StatusNamesRoundTrip) {
  for (TrialStatus s :
       {TrialStatus::Ok, TrialStatus::Unstable, TrialStatus::Error, TrialStatus::Escaped})
    EXPECT_EQ(trial_status_from_name(name(s)), s);
  EXPECT_EQ(name(TrialStatus::Escaped), "escaped");
  EXPECT_EQ(name(TrialStatus::Unstable), "unstable");
  EXPECT_FALSE(trial_status_from_name("").has_value());
}

}  // namespace
}  // namespace snakebot
