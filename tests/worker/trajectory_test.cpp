#include "worker/trajectory.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "ode_fixture.hpp"
#include "test_genomes.hpp"
#include "worker/trial.hpp"

namespace snakebot {
namespace {

class TrajectoryTest : public testing::OdeTest {};

TEST_F(TrajectoryTest, RecordsEveryControlStepAsCsv) {
  SimDef def;
  def.physics.trial_duration_s = 0.4;  // 10 control steps
  TrialRunner runner(def);
  TrajectoryRecorder rec;
  const TrialResult r = runner.run(testing::sidewinder(), TrialSpec{}, &rec);
  ASSERT_EQ(r.status, TrialStatus::Ok);
  ASSERT_EQ(rec.rows().size(), 11u);
  EXPECT_EQ(rec.rows().back().step, 10);
  EXPECT_NEAR(rec.rows().back().time_s, 0.4, 1e-12);
  // The last row's centre of mass is the one the result's progress is measured on.
  EXPECT_NEAR(rec.rows().back().centre_of_mass.x() - rec.rows().front().centre_of_mass.x(),
              r.progress_m, 1e-12);
  std::ostringstream out;
  rec.write_csv(out);
  std::istringstream in(out.str());
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("step,time_s,com_x,com_y,com_z,mid_x,mid_y,mid_z,seg0_x,", 0), 0u);
  EXPECT_NE(header.find(",seg14_z"), std::string::npos);
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 52);  // 53 columns
  }
  EXPECT_EQ(rows, 11);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 52);  // 53 columns
}

}  // namespace
}  // namespace snakebot
