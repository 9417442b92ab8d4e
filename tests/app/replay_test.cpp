// `snakebot replay`: a genome's trial as `eval` runs it, and a run's best genome in the trial that
// scored it (the recorded fitness given back), written as one page; bad input (genome, config,
// run folder, options) is exit 2 with a message and never touches an existing page.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_helpers.hpp"

namespace snakebot::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kGenomes = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/";
const std::string kSmoke = std::string(SNAKEBOT_SOURCE_DIR) + "/configs/smoke.toml";

// The JSON data inside a replay page.
json page_data(const std::string& page) {
  const std::string html = slurp(page);
  const std::string open = "<script id=\"replay-data\" type=\"application/json\">";
  const std::size_t from = html.find(open);
  if (from == std::string::npos) return json();
  const std::size_t to = html.find("</script>", from);
  return json::parse(html.substr(from + open.size(), to - from - open.size()));
}

TEST(Replay, WritesThePageOfTheTrialEvalRuns) {
  const std::string dir = scratch_dir("replay_genome");
  const std::string config = dir + "/short.toml";
  std::ofstream(config) << "[physics]\ntrial_duration_s = 2.0\n";
  const std::string trial =
      " --scene corridor --rough --map-seed 2 --trial-seed 4 --config " + config;
  const std::string page = dir + "/page.html";
  const CommandResult r = run_command(
      snakebot_command("replay " + kGenomes + "stage2-sensing.xml" + trial + " --out " + page));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("in the corridor (rough terrain, map seed 2)"));
  EXPECT_THAT(r.output, HasSubstr("wrote " + page + " ("));
  const CommandResult eval =
      run_command(snakebot_command("eval " + kGenomes + "stage2-sensing.xml --json" + trial));
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const json data = page_data(page);
  ASSERT_TRUE(data.is_object()) << "no data in the page";
  const json evaluated = json::parse(eval.output);
  EXPECT_EQ(data["trial"]["fitness"], evaluated["trials"][0]["fitness"]);
  EXPECT_EQ(data["trial"]["sensor_activations"], evaluated["trials"][0]["sensor_activations"]);
  EXPECT_EQ(data["trial"]["trial_seed"], 4);
  EXPECT_EQ(data["scene"]["map_seed"], 2);
  EXPECT_EQ(data["frames"]["count"], 51);
  EXPECT_EQ(data["title"], kGenomes + "stage2-sensing.xml");
}

TEST(Replay, ARunsBestGenomeGivesBackItsRecordedFitness) {
  const std::string dir = scratch_dir("replay_run");
  const std::string run = dir + "/run";
  const CommandResult evolved = run_command(
      snakebot_command("evolve --config " + kSmoke + " --out " + run + " --set fitness.trials=2"));
  ASSERT_EQ(evolved.exit_code, 0) << evolved.output;
  const CommandResult r = run_command(snakebot_command("replay --run " + run));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("trial 0 (0..1) of the 2 trials of stage-2 generation"));
  EXPECT_THAT(r.output, HasSubstr("(mean of 2 trials): identical\n"));
  EXPECT_THAT(r.output, HasSubstr("wrote " + run + "/replay.html ("));
  const json first = page_data(run + "/replay.html");
  ASSERT_TRUE(first.is_object());
  const CommandResult second =
      run_command(snakebot_command("replay --run " + run + " --trial 1 --out " + dir + "/2.html"));
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_THAT(second.output, HasSubstr("identical\n"));
  const json other = page_data(dir + "/2.html");
  EXPECT_NE(other["trial"]["trial_seed"], first["trial"]["trial_seed"]);
  // The replayed trials are those `eval --run` re-runs.
  const CommandResult eval = run_command(snakebot_command("eval --run " + run + " --json"));
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const json evaluated = json::parse(eval.output);
  EXPECT_EQ(first["trial"]["fitness"], evaluated["trials"][0]["fitness"]);
  EXPECT_EQ(other["trial"]["fitness"], evaluated["trials"][1]["fitness"]);

  const CommandResult beyond =
      run_command(snakebot_command("replay --run " + run + " --trial 2 --out " + dir + "/3.html"));
  EXPECT_EQ(beyond.exit_code, 2) << beyond.output;
  EXPECT_THAT(beyond.output,
              HasSubstr("--trial 2: the run scored its best genome in 2 trials; give 0..1"));
  EXPECT_FALSE(fs::exists(dir + "/3.html"));
}

// --genome K: a hall of fame's genome in the trial that scored it (--trial picks one of several),
// with the run's settings, and a pool's genome in the trial the options give.
TEST(Replay, AGenomeOfAHallOfFameOrAPoolByItsIndex) {
  const std::string dir = scratch_dir("replay_hall");
  const std::string run = dir + "/run";
  const CommandResult evolved =
      run_command(snakebot_command("evolve --config " + kSmoke + " --out " + run +
                                   " --set fitness.trials=2 run.hall_of_fame=3"));
  ASSERT_EQ(evolved.exit_code, 0) << evolved.output;
  const std::string hall = run + "/hall_of_fame.xml";
  const CommandResult r = run_command(
      snakebot_command("replay " + hall + " --genome 4 --trial 1 --out " + dir + "/4.html"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr(hall + " genome 4 (0..5): stage 1 rank 1 (0..2), fitness "));
  const json page = page_data(dir + "/4.html");
  ASSERT_TRUE(page.is_object());
  // The trial eval re-runs for that genome, with the run's 2-second trials.
  const CommandResult eval = run_command(snakebot_command("eval " + hall + " --genome 4 --json"));
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  const json evaluated = json::parse(eval.output);
  EXPECT_EQ(page["trial"]["trial_seed"], evaluated["genomes"][0]["trials"][1]["trial_seed"]);
  EXPECT_EQ(page["trial"]["fitness"], evaluated["genomes"][0]["trials"][1]["fitness"]);

  const CommandResult several =
      run_command(snakebot_command("replay " + hall + " --out " + dir + "/x.html"));
  EXPECT_EQ(several.exit_code, 2) << several.output;
  EXPECT_THAT(several.output,
              HasSubstr(hall + " holds 6 genomes, 0..5, and a page shows one: choose it with "
                               "--genome K"));
  const CommandResult beyond = run_command(
      snakebot_command("replay " + hall + " --genome 0 --trial 2 --out " + dir + "/x.html"));
  EXPECT_EQ(beyond.exit_code, 2) << beyond.output;
  EXPECT_THAT(beyond.output,
              HasSubstr("--trial 2: " + hall + " genome 0 (0..5) was scored in 2 trials, 0..1"));
  const CommandResult pool = run_command(snakebot_command(
      "replay " + run + "/pool.xml --genome 2 --scene corridor --out " + dir + "/p.html"));
  ASSERT_EQ(pool.exit_code, 0) << pool.output;
  EXPECT_THAT(pool.output, HasSubstr(run + "/pool.xml genome 2 (0..2) in the corridor"));
  const CommandResult pool_trial = run_command(snakebot_command(
      "replay " + run + "/pool.xml --genome 2 --trial 1 --out " + dir + "/x.html"));
  EXPECT_EQ(pool_trial.exit_code, 2) << pool_trial.output;
  EXPECT_THAT(pool_trial.output, HasSubstr("give the trial with --trial-seed"));
  EXPECT_FALSE(fs::exists(dir + "/x.html"));

  // Scored in one trial: the replay gives back the recorded fitness.
  const CommandResult one = run_command(snakebot_command("evolve --config " + kSmoke + " --out " +
                                                         dir + "/one --set run.hall_of_fame=3"));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const CommandResult best = run_command(snakebot_command(
      "replay " + dir + "/one/hall_of_fame.xml --genome 0 --out " + dir + "/best.html"));
  ASSERT_EQ(best.exit_code, 0) << best.output;
  EXPECT_THAT(best.output, HasSubstr("(hall_of_fame.xml), replayed "));
  EXPECT_THAT(best.output, HasSubstr("(mean of 1 trial): identical\n"));
  fs::remove_all(dir);
}

// Every bad input: exit 2, a message naming it, and the existing page untouched.
TEST(Replay, BadInputNeverWritesAPage) {
  const std::string dir = scratch_dir("replay_errors");
  const std::string page = dir + "/page.html";
  const auto untouched = [&] { return slurp(page) == "an earlier page"; };
  std::ofstream(page) << "an earlier page";

  const std::string good = kGenomes + "sidewinder.xml";
  std::ofstream(dir + "/truncated.xml") << slurp(good).substr(0, 200);
  const CommandResult truncated =
      run_command(snakebot_command("replay " + dir + "/truncated.xml --out " + page));
  EXPECT_EQ(truncated.exit_code, 2) << truncated.output;
  EXPECT_THAT(truncated.output, HasSubstr("truncated.xml"));
  EXPECT_TRUE(untouched());

  const CommandResult missing =
      run_command(snakebot_command("replay " + dir + "/nothing.xml --out " + page));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("nothing.xml"));

  const CommandResult pool =
      run_command(snakebot_command("replay " + kGenomes + "pool-example.xml --out " + page));
  EXPECT_EQ(pool.exit_code, 2) << pool.output;
  EXPECT_THAT(pool.output, HasSubstr("pool-example.xml"));
  EXPECT_TRUE(untouched());

  std::ofstream(dir + "/bad.toml") << "[physics]\ntrial_duration_s = -1\n";
  const CommandResult config = run_command(
      snakebot_command("replay " + good + " --config " + dir + "/bad.toml --out " + page));
  EXPECT_EQ(config.exit_code, 2) << config.output;
  EXPECT_THAT(config.output, HasSubstr("bad.toml:2"));
  EXPECT_TRUE(untouched());

  const CommandResult not_run =
      run_command(snakebot_command("replay --run " + dir + " --out " + page));
  EXPECT_EQ(not_run.exit_code, 2) << not_run.output;
  EXPECT_THAT(not_run.output, HasSubstr(dir + ": not a run folder"));
  EXPECT_TRUE(untouched());

  // A run folder whose summary.json is cut short.
  const std::string broken = dir + "/broken";
  fs::create_directories(broken);
  fs::copy_file(kSmoke, broken + "/config.toml");
  std::ofstream(broken + "/summary.json") << "{\"status\": \"finished\", \"best_fit";
  const CommandResult cut =
      run_command(snakebot_command("replay --run " + broken + " --out " + page));
  EXPECT_EQ(cut.exit_code, 2) << cut.output;
  EXPECT_THAT(cut.output, HasSubstr("summary.json"));
  EXPECT_TRUE(untouched());

  const CommandResult no_folder =
      run_command(snakebot_command("replay " + good + " --out " + dir + "/none/page.html"));
  EXPECT_EQ(no_folder.exit_code, 2) << no_folder.output;
  EXPECT_THAT(no_folder.output, HasSubstr("does not exist"));
  const CommandResult onto_folder =
      run_command(snakebot_command("replay " + good + " --out " + dir));
  EXPECT_EQ(onto_folder.exit_code, 2) << onto_folder.output;
  EXPECT_THAT(onto_folder.output, HasSubstr("is a folder"));
  const CommandResult no_out = run_command(snakebot_command("replay " + good));
  EXPECT_EQ(no_out.exit_code, 2) << no_out.output;
  EXPECT_THAT(no_out.output, HasSubstr("needs --out FILE.html"));
  const CommandResult scene =
      run_command(snakebot_command("replay " + good + " --scene moon --out " + page));
  EXPECT_EQ(scene.exit_code, 2) << scene.output;
  const CommandResult plain_rough =
      run_command(snakebot_command("replay " + good + " --rough --out " + page));
  EXPECT_EQ(plain_rough.exit_code, 2) << plain_rough.output;
  EXPECT_THAT(plain_rough.output, HasSubstr("shapes only the corridor: add --scene corridor"));
  const CommandResult trial_alone =
      run_command(snakebot_command("replay " + good + " --trial 2 --out " + page));
  EXPECT_EQ(trial_alone.exit_code, 2) << trial_alone.output;
  EXPECT_TRUE(untouched());
  EXPECT_FALSE(fs::exists(page + ".tmp"));
}

// --video and --filmstrip: every option checked before the trial, an existing file left alone,
// and a missing program named with the command that installs it (a failure of the machine, exit
// 1). Rendering itself is tested in a browser (tests/scripts/replay_video_test.py).
TEST(Replay, BadVideoOptionsNeverWriteAFile) {
  const std::string dir = scratch_dir("replay_video_errors");
  const std::string good = kGenomes + "sidewinder.xml";
  const std::string gif = dir + "/gait.gif";
  std::ofstream(gif) << "an earlier video";
  const struct {
    std::string args;
    std::string says;
  } cases[] = {
      {"--video " + dir + "/gait.avi", ".gif or .mp4"},
      {"--video " + dir + "/gait", ".gif or .mp4"},
      {"--video " + dir + "/gait.mp4 --video-size 321x180", "even width and height"},
      {"--video " + gif + " --video-size 10x10", "16..3840"},
      {"--video " + gif + " --video-size big", "WIDTHxHEIGHT"},
      {"--video " + gif + " --fps 0", "--fps"},
      {"--video " + gif + " --speed 100", "--speed"},
      {"--video " + dir + "/none/gait.gif", "does not exist"},
      {"--video " + dir, "is a folder"},
      {"--filmstrip " + dir + "/strip.jpg", "a filmstrip is a PNG"},
      {"--filmstrip " + dir + "/strip.png --frames 0", "--frames"},
      {"--out " + dir + "/p.html --fps 5", "--fps and --speed need --video"},
      {"--video " + gif + " --frames 3", "--frames needs --filmstrip"},
      {"--out " + dir + "/p.html --video-size 320x180", "--video-size needs"},
      {"--out " + gif + " --video " + gif, "also the page's file"},
  };
  for (const auto& c : cases) {
    const CommandResult r = run_command(snakebot_command("replay " + good + " " + c.args));
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.says)) << c.args;
  }
  EXPECT_EQ(slurp(gif), "an earlier video");
  EXPECT_FALSE(fs::exists(dir + "/p.html"));

  // A PATH with a chromium but no ffmpeg, then one with neither (each with `env`, which
  // snakebot_command starts the command with).
  const auto path_with = [&](const std::string& name, bool chromium) {
    const std::string bin = dir + "/" + name;
    fs::create_directories(bin);
    fs::create_symlink("/usr/bin/env", bin + "/env");
    if (chromium) {
      std::ofstream(bin + "/chromium") << "#!/bin/sh\nexit 1\n";
      fs::permissions(bin + "/chromium", fs::perms::owner_all);
    }
    return "PATH=" + bin + " ";
  };
  const CommandResult no_ffmpeg =
      run_command(path_with("bin1", true) + snakebot_command("replay " + good + " --video " + gif));
  EXPECT_EQ(no_ffmpeg.exit_code, 1) << no_ffmpeg.output;
  EXPECT_THAT(no_ffmpeg.output, HasSubstr("ffmpeg not found"));
  EXPECT_THAT(no_ffmpeg.output, HasSubstr("apt-get install ffmpeg"));
  EXPECT_THAT(no_ffmpeg.output, Not(HasSubstr("fitness")));  // before the trial
  const CommandResult no_chromium =
      run_command(path_with("bin2", false) +
                  snakebot_command("replay " + good + " --filmstrip " + dir + "/s.png"));
  EXPECT_EQ(no_chromium.exit_code, 1) << no_chromium.output;
  EXPECT_THAT(no_chromium.output, HasSubstr("chromium not found"));
  EXPECT_THAT(no_chromium.output, HasSubstr("apt-get install chromium"));
  EXPECT_EQ(slurp(gif), "an earlier video");
}

}  // namespace
}  // namespace snakebot::testing
