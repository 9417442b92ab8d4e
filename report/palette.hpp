// The colour of each arm in the report's figures, so that an arm looks the same in all of them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/run/experiment_folder.hpp"

namespace snakebot::report {

// The name under which a figure draws the shared stage-1 runs (experiment.shared_stage1): not an
// arm, but a series in a colour of its own.
inline constexpr const char* kSharedStage1Series = "shared";

// Each arm's colour ("#rrggbb"): the paper's three approaches keep theirs (canonical dark grey,
// seeding blue, GT red), the shared stage 1 purple; other arms (ablations such as gt-literal) take
// the next of a few more, in the experiment folder's order.
class ArmPalette {
 public:
  explicit ArmPalette(const ExperimentFolder& ex);
  std::string of(const std::string& arm) const;
  // The same, mostly transparent (gnuplot's #AARRGGBB, AA = 0 opaque): a single run's line, faint
  // alone and darker where many runs pass; more transparent when more than 25 runs are drawn, so
  // that one of 40 or 80 runs still reads.
  std::string faint(const std::string& arm, std::size_t runs_drawn) const;

 private:
  std::vector<std::string> others_;
};

}  // namespace snakebot::report
