// Whole-file reads and the two crash-safe writers, including many processes racing on one name
// (the way the tasks of a Slurm array job share an experiment folder).
#include "common/base/text_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/base/errors.hpp"
#include "support/files.hpp"
#include "support/input_error.hpp"
#include "support/scratch_dir.hpp"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path fresh_dir(const std::string& name) {
  return testing::fresh_scratch_dir("text_file_" + name);
}

// Names in `dir` other than `keep`: temporary files left behind.
std::vector<std::string> leftovers(const fs::path& dir, const std::string& keep) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != keep) out.push_back(e.path().filename().string());
  return out;
}

// Runs `body(child_index)` in `children` forked processes at once; returns their exit codes
// (-1 for a child that did not exit normally).
template <class Body>
std::vector<int> run_children(int children, Body body) {
  std::vector<pid_t> pids;
  for (int c = 0; c < children; ++c) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      int code = 0;
      try {
        code = body(c);
      } catch (...) {
        code = 1;
      }
      ::_exit(code);
    }
    pids.push_back(pid);
  }
  std::vector<int> codes;
  for (const pid_t pid : pids) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    codes.push_back(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  return codes;
}

TEST(TextFile, AtomicWriteReplacesContentAndLeavesNoTemporaryFile) {
  const fs::path dir = fresh_dir("atomic");
  const std::string path = (dir / "a.txt").string();
  write_file_atomically(path, "first\n");
  write_file_atomically(path, "second\n");
  EXPECT_EQ(read_text_file(path), "second\n");
  EXPECT_TRUE(leftovers(dir, "a.txt").empty());
}

TEST(TextFile, ConcurrentAtomicWritersAllSucceedAndOneWholeContentWins) {
  const fs::path dir = fresh_dir("atomic-race");
  const std::string path = (dir / "shared.txt").string();
  const std::vector<int> codes = run_children(8, [&](int c) {
    const std::string text(4096, static_cast<char>('a' + c));
    for (int i = 0; i < 200; ++i)
      write_file_atomically(path, text);
    return 0;
  });
  EXPECT_THAT(codes, ::testing::Each(0));
  const std::string final_text = read_text_file(path);
  ASSERT_EQ(final_text.size(), 4096u);
  EXPECT_EQ(final_text, std::string(4096, final_text[0]));
  EXPECT_TRUE(leftovers(dir, "shared.txt").empty());
}

TEST(TextFile, WriteIfAbsentHasExactlyOneWinnerAmongRacers) {
  const fs::path dir = fresh_dir("absent-race");
  for (int round = 0; round < 20; ++round) {
    const std::string path = (dir / ("design-" + std::to_string(round) + ".toml")).string();
    // Exit code 0: this child wrote the file; 3: it found a complete file already there.
    const std::vector<int> codes = run_children(6, [&](int c) {
      const std::string mine(1000, static_cast<char>('a' + c));
      if (write_file_if_absent(path, mine) == PublishOutcome::Written) return 0;
      const std::string there = read_text_file(path);
      return there.size() == 1000u && there == std::string(1000, there[0]) ? 3 : 1;
    });
    EXPECT_THAT(codes, ::testing::UnorderedElementsAre(0, 3, 3, 3, 3, 3)) << "round " << round;
  }
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_THAT(e.path().filename().string(), ::testing::StartsWith("design-"));
}

TEST(TextFile, WriteIfAbsentKeepsWhatIsThere) {
  const fs::path dir = fresh_dir("absent");
  const std::string path = (dir / "x.toml").string();
  EXPECT_EQ(write_file_if_absent(path, "one"), PublishOutcome::Written);
  EXPECT_EQ(write_file_if_absent(path, "two"), PublishOutcome::AlreadyThere);
  EXPECT_EQ(read_text_file(path), "one");
  EXPECT_TRUE(leftovers(dir, "x.toml").empty());
}

TEST(TextFile, TemporaryFilesAreKnownByTheirNameAndRemoved) {
  EXPECT_EQ(temporary_file_target("stats.csv.tmp.4711.3"), "stats.csv");
  EXPECT_EQ(temporary_file_target("checkpoint.prev.xml.tmp.1.0"), "checkpoint.prev.xml");
  for (const char* not_one : {"stats.csv", "stats.csv.tmp.", "stats.csv.tmp.1", "x.tmp.1.a",
                              "x.tmp.a.1", ".tmp.1.2", "x.tmpx1.2", "x.tmp.1.2.txt"})
    EXPECT_EQ(temporary_file_target(not_one), std::nullopt) << not_one;
  const fs::path dir = fresh_dir("temporaries");
  testing::spit(dir / "stats.csv", "kept");
  testing::spit(dir / "stats.csv.tmp.99999999.0", "left by a killed write");
  testing::spit(dir / "checkpoint.xml.tmp.12.7", "");
  testing::spit(dir / "notes.tmp.txt", "kept");
  EXPECT_EQ(remove_temporary_files(dir.string()),
            (std::vector<std::string>{"checkpoint.xml.tmp.12.7", "stats.csv.tmp.99999999.0"}));
  EXPECT_EQ(leftovers(dir, "stats.csv"), std::vector<std::string>{"notes.tmp.txt"});
  EXPECT_TRUE(remove_temporary_files(dir.string()).empty());
  fs::remove_all(dir);
}

TEST(TextFile, ErrorsNameTheFile) {
  const fs::path dir = fresh_dir("errors");
  std::string e = testing::input_error_of([&] { read_text_file((dir / "none.xml").string()); });
  EXPECT_THAT(e, HasSubstr("none.xml: cannot open: No such file"));
  e = testing::input_error_of([&] { read_text_file(dir.string()); });
  EXPECT_THAT(e, HasSubstr("not a regular file"));
  try {
    write_file_atomically((dir / "missing-folder" / "f.txt").string(), "x");
    ADD_FAILURE() << "no error";
  } catch (const RuntimeFailure& f) {
    EXPECT_THAT(f.what(), HasSubstr("missing-folder/f.txt: cannot write (open"));
  }
}

}  // namespace
}  // namespace snakebot
