// Running the external programs the report and the replay use (gnuplot, Chromium, ffmpeg) through
// /bin/sh: one way to quote their arguments, find them and run them with their output kept.
#pragma once

#include <filesystem>
#include <string>

namespace snakebot::report {

// `s` in single quotes for the shell: 'it'\''s'.
std::string shell_quote(const std::string& s);

// Whether `name` is a program on PATH (`command -v name` succeeds).
bool have_program(const std::string& name);

// Runs `command` with /bin/sh, its standard output and error appended to `log`; returns its exit
// status (0 = success).
int run_logged(const std::string& command, const std::filesystem::path& log);

// Whether a status of run_logged() says the program was stopped by SIGINT or SIGTERM (ctrl-C
// reaches the whole foreground group: the program and us).
bool interrupted(int status);

// The last `max_chars` characters of the text file `path` ("" if it cannot be read): what an
// error message quotes of a program's log.
std::string log_tail(const std::filesystem::path& path, std::size_t max_chars = 600);

}  // namespace snakebot::report
