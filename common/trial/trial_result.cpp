#include "common/trial/trial_result.hpp"

#include <array>
#include <utility>

#include "common/base/name_table.hpp"

namespace snakebot {

namespace {
constexpr std::array<std::pair<std::string_view, TrialStatus>, 4> kStatusNames = {
    {{"ok", TrialStatus::Ok},
     {"unstable", TrialStatus::Unstable},
     {"error", TrialStatus::Error},
     {"escaped", TrialStatus::Escaped}}};
}  // namespace

std::string_view name(TrialStatus s) {
  return name_of(kStatusNames, s);
}
std::optional<TrialStatus> trial_status_from_name(std::string_view n) {
  return from_name(kStatusNames, n);
}

}  // namespace snakebot
