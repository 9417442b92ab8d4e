// RAII around ODE's C handles: the library's lifetime, worlds, spaces and joint groups.
#pragma once

#include <ode/ode.h>

#include <memory>
#include <string>

namespace snakebot {

// Initialises ODE once per process (dInitODE2) and closes it at exit. Call before any ODE use;
// cheap after the first call.
void ensure_ode_initialised();

// ODE's configuration string, e.g. "ODE_double_precision ...".
std::string ode_configuration();

struct WorldDeleter {
  void operator()(dWorldID w) const { dWorldDestroy(w); }
};
struct SpaceDeleter {
  void operator()(dSpaceID s) const { dSpaceDestroy(s); }
};
struct JointGroupDeleter {
  void operator()(dJointGroupID g) const { dJointGroupDestroy(g); }
};

using WorldPtr = std::unique_ptr<std::remove_pointer_t<dWorldID>, WorldDeleter>;
using SpacePtr = std::unique_ptr<std::remove_pointer_t<dSpaceID>, SpaceDeleter>;
using JointGroupPtr = std::unique_ptr<std::remove_pointer_t<dJointGroupID>, JointGroupDeleter>;

}  // namespace snakebot
