// The replay page writer: the trial it records is the trial evolution runs, its data says what the
// trial did (frames, rays, progress, fitness, the scene's boxes), the page inlines everything and
// cannot be ended early by a title, and a failed write leaves an existing page alone.
#include "report/replay_page.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "common/base/errors.hpp"
#include "common/genome/genome_xml.hpp"
#include "support/files.hpp"
#include "worker/trial.hpp"

namespace snakebot::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/";

Genome genome(const std::string& name) {
  return read_genome_file(kGenomes + name, GenomeRules{Sensing::On, TreeLimits{}});
}

// A 2-second trial of the shipped sensing genome in the rough corridor.
class ReplayPageTest : public ::testing::Test {
 protected:
  ReplayPageTest() {
    def_.physics.trial_duration_s = 2.0;
    trial_ = record_replay_trial(genome("stage2-sensing.xml"), def_, spec_);
  }
  SimDef def_;
  TrialSpec spec_{SceneSpec{SceneKind::Corridor, Terrain::Rough, 1}, 3};
  ReplayTrial trial_;
};

TEST_F(ReplayPageTest, RecordsTheTrialEvolutionRuns) {
  const TrialResult alone = TrialRunner(def_).run(genome("stage2-sensing.xml"), spec_);
  ASSERT_EQ(alone.status, TrialStatus::Ok);
  EXPECT_EQ(trial_.result.fitness, alone.fitness);
  EXPECT_EQ(trial_.result.pose_hash, alone.pose_hash);
  EXPECT_EQ(trial_.rows.size(), 51u);
  EXPECT_TRUE(trial_.sensing);
  EXPECT_FALSE(record_replay_trial(genome("sidewinder.xml"), def_, spec_).sensing);
}

TEST_F(ReplayPageTest, DataHoldsEveryFrameRayAndBox) {
  const json data = json::parse(replay_data_json(trial_));
  EXPECT_EQ(data["format"], "snakebot-replay");
  EXPECT_EQ(data["version"], 1);
  EXPECT_EQ(data["segment_count"], 15);
  EXPECT_EQ(data["segment_radius_m"], def_.physics.segment_radius_m);
  const json& f = data["frames"];
  const std::size_t n = trial_.rows.size();
  ASSERT_EQ(f["count"], n);
  ASSERT_EQ(f["com"].size(), 3 * n);
  ASSERT_EQ(f["segments"].size(), 45 * n);
  ASSERT_EQ(f["rays"].size(), 60 * n);
  ASSERT_EQ(f["fitness"].size(), n);
  // Positions in 0.1 mm: segment 4 of frame 20.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(f["segments"][(20 * 15 + 4) * 3 + c].get<double>() * kReplayUnitM,
                trial_.rows[20].segments[4][c], 0.5e-4);
  // The last frame's fitness is the trial's, bit for bit; progress is the trial's too.
  EXPECT_EQ(f["fitness"][n - 1].get<double>(), trial_.result.fitness);
  EXPECT_EQ(f["progress_m"][n - 1].get<double>(), trial_.result.progress_m);
  EXPECT_EQ(f["fitness"][0].get<double>(), 0.0);
  // Every hit the trial counted is a ray of state 2, with its end on the ray.
  int hits = 0;
  int cast = 0;
  for (std::size_t r = 0; r < f["rays"].size(); r += 4) {
    const int state = f["rays"][r];
    ASSERT_TRUE(state >= 0 && state <= 2) << r;
    hits += state == 2;
    cast += state != 0;
  }
  EXPECT_EQ(hits, trial_.result.sensor_activations);
  EXPECT_GT(cast, hits);
  EXPECT_EQ(data["trial"]["sensor_activations"], trial_.result.sensor_activations);
  EXPECT_EQ(data["trial"]["status"], "ok");
  EXPECT_EQ(data["trial"]["sensing"], true);

  const json& scene = data["scene"];
  EXPECT_EQ(scene["kind"], "corridor");
  EXPECT_EQ(scene["terrain"], "rough");
  const SceneLayout layout = make_scene_layout(def_, spec_.scene);
  ASSERT_EQ(scene["boxes"].size(), layout.boxes.size());
  int walls = 0, tall = 0, rough = 0;
  for (const json& b : scene["boxes"]) {
    walls += b["kind"] == "wall";
    tall += b["kind"] == "tall_box";
    rough += b["kind"] == "rough";
  }
  EXPECT_EQ(walls, 3);  // the two side walls and the closed end
  EXPECT_EQ(tall, 2 * def_.scene.tall_boxes_per_group);
  EXPECT_EQ(rough, def_.scene.rough_box_count);
  EXPECT_EQ(scene["way_m"].get<double>(), layout.way_m());
}

TEST_F(ReplayPageTest, PageInlinesEverythingAndTheDataCannotEndItsScript) {
  trial_.title = "a </script><script>alert(1)</script> title";
  const std::string html = replay_page_html(trial_);
  EXPECT_EQ(html.find("/*@"), std::string::npos) << "a placeholder is left";
  EXPECT_NE(html.find("REVISION=\"111\""), std::string::npos) << "three.js is not inlined";
  EXPECT_NE(html.find("OrbitControls"), std::string::npos);
  EXPECT_NE(html.find("snakebot replay viewer"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos) << "the page must load nothing";
  const std::string open = "<script id=\"replay-data\" type=\"application/json\">";
  const std::size_t from = html.find(open);
  ASSERT_NE(from, std::string::npos);
  const std::size_t to = html.find("</script>", from);
  const std::string text = html.substr(from + open.size(), to - from - open.size());
  EXPECT_EQ(text, replay_data_json(trial_));
  EXPECT_EQ(json::parse(text)["title"], trial_.title);
}

TEST_F(ReplayPageTest, NoFrameOrANonFinitePositionIsAFailure) {
  ReplayTrial empty = trial_;
  empty.rows.clear();
  EXPECT_THROW(replay_data_json(empty), RuntimeFailure);
  ReplayTrial bad = trial_;
  bad.rows[7].segments[3].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(replay_data_json(bad), RuntimeFailure);
}

TEST(ReplayPageFile, WritesAtomicallyAndLeavesAnExistingPageAloneOnFailure) {
  const fs::path dir = fs::path(::testing::TempDir()) / "replay_page_file";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path page = dir / "page.html";
  write_replay_page(page, "<html>one</html>");
  EXPECT_EQ(testing::slurp(page), "<html>one</html>");
  EXPECT_FALSE(fs::exists(dir / "page.html.tmp"));
  // The temporary file cannot be created (a folder has its name): the old page stays.
  fs::create_directories(dir / "page.html.tmp");
  EXPECT_THROW(write_replay_page(page, "<html>two</html>"), RuntimeFailure);
  EXPECT_EQ(testing::slurp(page), "<html>one</html>");
  EXPECT_THROW(write_replay_page(dir / "missing" / "page.html", "x"), RuntimeFailure);
}

}  // namespace
}  // namespace snakebot::report
