// Whole-file reads and crash-safe writes of small text files (configs, genomes, checkpoints,
// run-folder files). Several processes may write into one folder at once (Slurm array tasks
// share an experiment folder), so temporary files are named per process and per call.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace snakebot {

// The whole content of a regular file. InputError "PATH: cannot open: ..." when it is missing,
// unreadable or not a regular file (a fifo or a device could block or never end).
std::string read_text_file(const std::string& path);

// Writes `text` to `path` through a uniquely named temporary file in the same folder, fsync and
// rename: a reader (or a crash) sees the old content or the new one, never a part. RuntimeFailure
// on error; the temporary file is removed.
void write_file_atomically(const std::string& path, const std::string& text);

enum class PublishOutcome { Written, AlreadyThere };

// Creates `path` with `text` only if no file of that name exists, atomically (link(2) of a
// complete temporary file), so that of several processes racing to create it exactly one wins
// and the others see the winner's complete file. Returns AlreadyThere when it existed.
PublishOutcome write_file_if_absent(const std::string& path, const std::string& text);

// The file a temporary file of the two writers above was for ("stats.csv" for
// "stats.csv.tmp.4711.3"), or nothing if `name` is not one.
std::optional<std::string> temporary_file_target(std::string_view name);

// Removes the temporary files that writes interrupted by a crash or a kill left in `dir`, and
// returns their names. Only for a folder no other process writes into (a run folder, under its
// lock): a live writer's temporary file would go too.
std::vector<std::string> remove_temporary_files(const std::string& dir);

}  // namespace snakebot
