#include "common/run/run_status.hpp"

#include <array>
#include <utility>

#include "common/base/name_table.hpp"

namespace snakebot {

namespace {
constexpr std::array<std::pair<std::string_view, RunStatus>, 3> kRunStatusNames = {
    {{"running", RunStatus::Running},
     {"stopped", RunStatus::Stopped},
     {"finished", RunStatus::Finished}}};
}  // namespace

std::string_view name(RunStatus s) {
  return name_of(kRunStatusNames, s);
}

std::optional<RunStatus> run_status_from_name(std::string_view n) {
  return from_name(kRunStatusNames, n);
}

}  // namespace snakebot
