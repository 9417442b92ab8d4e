// Figure 6's panels from recorded trials: a best-of-run bot's trajectory over its trial's map
// (report/figure6.hpp draws them), on the run's own map or on unseen map 0.
#pragma once

#include <cstdint>
#include <string>

#include "report/figure6.hpp"
#include "report/replay_page.hpp"

namespace snakebot::report {

// Where Figure 6 re-runs a best genome: on its run's own corridor map, exactly as the evolution
// evaluated it (the paper's figure), or on unseen robustness map 0.
enum class Figure6Map : std::uint8_t { Evolution, Unseen };

// A recorded trial as a Figure 6 panel named `name` with `title`: the centre of mass and segment 7
// seen from above, over the trial's map (walls, tall boxes, the rough terrain's boxes), with the
// exit and the line of fitness 100. The area shown: in the corridor the corridor itself, from its
// closed end to 0.3 m beyond its exit (a bot that leaves it is cut at the edge); on the plain the
// path's own extent.
TrajectoryPanel trajectory_panel(const std::string& name, const std::string& title,
                                 const ReplayTrial& trial);

}  // namespace snakebot::report
