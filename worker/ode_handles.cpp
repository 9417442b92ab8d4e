#include "worker/ode_handles.hpp"

#include <cstdlib>
#include <mutex>

namespace snakebot {

void ensure_ode_initialised() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    std::atexit([] { dCloseODE(); });
  });
}

std::string ode_configuration() {
  ensure_ode_initialised();
  return dGetConfiguration();
}

}  // namespace snakebot
