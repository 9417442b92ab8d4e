// The subcommands of the snakebot executable. Each adds itself to the CLI and sets `run` to the
// function that executes it once the command line is parsed; `run` returns the exit code.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace snakebot::app {

using CommandRun = std::function<int()>;

void add_version_command(CLI::App& app, CommandRun& run);
// `snakebot show GENOME.xml [--raw]`: a genome's trees as infix and its decoded LRF parameters.
void add_show_command(CLI::App& app, CommandRun& run);
// `snakebot eval GENOME.xml [--scene plain|corridor] [--rough] [--map-seed N] [--trial-seed N]
// [--trials N] [--trajectory FILE.csv] [--json] [--config FILE]`: trials of one genome.
void add_eval_command(CLI::App& app, CommandRun& run);
void add_evolve_command(CLI::App& app, CommandRun& run);
void add_experiment_command(CLI::App& app, CommandRun& run);
void add_report_command(CLI::App& app, CommandRun& run);

}  // namespace snakebot::app
