#include "worker/trajectory.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "common/base/errors.hpp"
#include "common/genome/genome_xml.hpp"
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

// A sensing genome in the rough corridor: recording changes nothing in the result, and the rays
// recorded are those the trial counted.
TEST_F(TrajectoryTest, RecordsTheRaysOfEveryControlStepWithoutChangingTheTrial) {
  const Genome genome =
      read_genome_file(std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/stage2-sensing.xml",
                       GenomeRules{Sensing::On, TreeLimits{}});
  SimDef def;
  def.physics.trial_duration_s = 4.0;
  const TrialSpec spec{SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, 3};
  TrialRunner runner(def);
  const TrialResult alone = runner.run(genome, spec);
  TrajectoryRecorder rec;
  const TrialResult recorded = runner.run(genome, spec, &rec);
  ASSERT_EQ(alone.status, TrialStatus::Ok) << alone.message;
  EXPECT_EQ(recorded.pose_hash, alone.pose_hash);
  EXPECT_EQ(recorded.fitness, alone.fitness);
  EXPECT_EQ(recorded.sensor_activations, alone.sensor_activations);
  ASSERT_GT(alone.sensor_activations, 0);
  ASSERT_EQ(rec.rows().size(), 101u);

  int hits = 0;
  int cast = 0;
  const double reach = def.physics.segment_radius_m + decode(genome.lrf).range_cm / 100.0;
  for (const TrajectoryRow& row : rec.rows())
    for (int i = 0; i < kSegmentCount; ++i) {
      const LrfRay& ray = row.rays[static_cast<std::size_t>(i)];
      EXPECT_EQ(ray.start, row.segments[static_cast<std::size_t>(i)]) << row.step;
      const double length = (ray.end - ray.start).norm();
      if (ray.state == RayState::Off) {
        EXPECT_EQ(length, 0.0);
      } else if (ray.state == RayState::Clear) {
        EXPECT_NEAR(length, reach, 1e-9);
      } else {
        EXPECT_LE(length, reach + 1e-9);
      }
      hits += ray.state == RayState::Hit ? 1 : 0;
      cast += ray.state == RayState::Off ? 0 : 1;
    }
  EXPECT_EQ(hits, alone.sensor_activations);
  EXPECT_GT(cast, hits);
  // The last pose casts no ray: the trial ends there.
  for (const LrfRay& ray : rec.rows().back().rays)
    EXPECT_EQ(ray.state, RayState::Off);
}

TEST(TrajectoryRecorder, RaysNeedTheirStepsPose) {
  TrajectoryRecorder rec;
  EXPECT_THROW(rec.record_rays(0, LrfRays{}), RuntimeFailure);
}

}  // namespace
}  // namespace snakebot
