// snakebot: evolves the locomotion and sensing of a simulated snake-like robot with GP.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "common/base/errors.hpp"
#include "common/base/suggest.hpp"

namespace {

// The subcommand the command line chose, if any.
const CLI::App* chosen_command(const CLI::App& app) {
  const CLI::App* command = nullptr;
  for (const CLI::App* sub : app.get_subcommands())
    command = sub;
  return command;
}

// "did you mean" lines for the arguments nobody took that look like a misspelt option of the
// chosen command (or a misspelt command).
std::vector<std::string> suggestions_for_extras(const CLI::App& app) {
  const CLI::App* command = chosen_command(app);
  std::vector<std::string> names;
  if (command != nullptr) {
    for (const CLI::Option* o : command->get_options())
      for (const std::string& n : o->get_lnames())
        names.push_back("--" + n);
  } else {
    for (const CLI::App* sub : app.get_subcommands({}))
      names.push_back(sub->get_name());
  }
  const std::vector<std::string> extras =
      command != nullptr ? command->remaining() : app.remaining();
  std::vector<std::string> lines;
  for (const std::string& extra : extras) {
    // "--opt=value" is matched on its option part.
    const std::string word = extra.substr(0, extra.find('='));
    if (command != nullptr && word.rfind("--", 0) != 0) continue;
    if (const auto near = snakebot::closest_name(word, names))
      lines.push_back(word + ": did you mean " + *near + "?");
  }
  return lines;
}

// What a bad command line gets: the suggestions if there are any, else what is wrong, in the
// project's words, and where the options are listed. Not CLI11's "Run with --help" line, which
// says nothing the message does not.
std::vector<std::string> parse_error_lines(const CLI::App& app, const CLI::ParseError& e) {
  std::vector<std::string> lines = suggestions_for_extras(app);
  if (!lines.empty()) return lines;
  const CLI::App* command = chosen_command(app);
  if (command == nullptr) {
    std::string commands;
    for (const CLI::App* sub : app.get_subcommands({}))
      commands += (commands.empty() ? "" : ", ") + sub->get_name();
    const std::vector<std::string> extras = app.remaining();
    if (!extras.empty() && extras.front().rfind('-', 0) != 0)
      return {"unknown command " + extras.front() + "; the commands are " + commands +
              " (snakebot --help describes them)"};
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::RequiredError))
      return {"give a command: " + commands + " (snakebot --help describes them)"};
    return {e.what()};
  }
  const std::string name = command->get_name();
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::ExtrasError)) {
    for (const std::string& extra : command->remaining())
      lines.push_back(name + ": " +
                      (extra.rfind('-', 0) == 0 ? "unknown option " : "unexpected argument ") +
                      extra + " (snakebot " + name + " --help lists its options)");
    if (!lines.empty()) return lines;
  }
  // Named after the command, once ("seed: --pool is required").
  const std::string what = e.what();
  if (what.rfind(name + ":", 0) == 0) return {what};
  return {name + ": " + what};
}

}  // namespace

int main(int argc, char** argv) {
  using snakebot::ExitCode;
  CLI::App app{"snakebot: genetic-transposition GP for a simulated snake-like robot (ODE + MPI)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SNAKEBOT_VERSION);
  // Every option's --help line shows its default (the commands add theirs after this).
  app.option_defaults()->always_capture_default();
  // Declared first, so it ends last: MPI_Finalize after the error message below.
  snakebot::app::MpiSession mpi;
  snakebot::app::CommandRun run;
  snakebot::app::add_version_command(app, run);
  snakebot::app::add_show_command(app, run);
  snakebot::app::add_eval_command(app, run);
  snakebot::app::add_seed_command(app, run);
  snakebot::app::add_replay_command(app, run);
  snakebot::app::add_evolve_command(app, run, mpi);
  snakebot::app::add_experiment_command(app, run, mpi);
  snakebot::app::add_report_command(app, run, mpi);
  snakebot::app::add_status_command(app, run);
  // A required option has no default worth showing.
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
    for (CLI::Option* option : command->get_options([](CLI::Option*) { return true; }))
      if (option->get_required()) option->default_str("");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are not errors; bad command lines are bad input (exit 2).
    if (e.get_exit_code() == 0) return app.exit(e);
    for (const std::string& line : parse_error_lines(app, e))
      std::fprintf(stderr, "snakebot: error: %s\n", line.c_str());
    return static_cast<int>(ExitCode::BadInput);
  }
  // Every error is caught once, here, and becomes a message and an exit code
  // (common/base/errors.hpp).
  try {
    return run ? run() : 0;
  } catch (...) {
    const snakebot::ErrorExit ended = snakebot::error_exit(std::current_exception());
    std::fprintf(stderr, "%s\n", ended.message.c_str());
    return static_cast<int>(ended.code);
  }
}
