#include "report/shell.hpp"

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

namespace snakebot::report {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool have_program(const std::string& name) {
  std::string command = "command -v ";
  command.append(shell_quote(name)).append(" >/dev/null 2>&1");
  return std::system(command.c_str()) == 0;
}

int run_logged(const std::string& command, const std::filesystem::path& log) {
  std::string full = "(";
  full.append(command).append(") >> ").append(shell_quote(log.string())).append(" 2>&1");
  const int status = std::system(full.c_str());
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool interrupted(int status) {
  // A program killed by a signal: sh exits with 128 + its number.
  return status == 128 + SIGINT || status == 128 + SIGTERM;
}

std::string log_tail(const std::filesystem::path& path, std::size_t max_chars) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (s.size() > max_chars) s = std::string("...").append(s, s.size() - max_chars);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    s.pop_back();
  return s;
}

}  // namespace snakebot::report
