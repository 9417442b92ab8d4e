#include "report/palette.hpp"

#include <algorithm>
#include <iterator>

namespace snakebot::report {

ArmPalette::ArmPalette(const ExperimentFolder& ex) {
  for (const ArmRuns& a : ex.arms)
    if (a.name != "canonical" && a.name != "seeding" && a.name != "gt") others_.push_back(a.name);
}

std::string ArmPalette::of(const std::string& arm) const {
  if (arm == kSharedStage1Series) return "#6a3d9a";
  if (arm == "canonical") return "#303030";
  if (arm == "seeding") return "#0040c0";
  if (arm == "gt") return "#c02020";
  static constexpr const char* kMore[] = {"#208020", "#7030a0", "#d07000", "#008080", "#806020"};
  const auto at = std::find(others_.begin(), others_.end(), arm);
  return kMore[static_cast<std::size_t>(at - others_.begin()) % std::size(kMore)];
}

std::string ArmPalette::faint(const std::string& arm, std::size_t runs_drawn) const {
  std::string c = of(arm);
  c.insert(1, runs_drawn > 25 ? "d0" : "b0");
  return c;
}

}  // namespace snakebot::report
