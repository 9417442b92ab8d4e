#include <cstdio>

#include <ode/ode.h>
#include <spdlog/version.h>
#include <pugixml.hpp>

#include "app/commands.hpp"
#include "build_commit.hpp"
#include "common/cluster/mpi_env.hpp"
#include "worker/ode_handles.hpp"

namespace snakebot::app {

void add_version_command(CLI::App& app, CommandRun& run) {
  CLI::App* cmd = app.add_subcommand("version", "Print the versions of snakebot and its libraries");
  cmd->callback([&run] {
    run = [] {
      std::printf("snakebot %s\n", SNAKEBOT_VERSION);
      // An experiment folder's build.txt records this.
      std::printf("commit: %s\n", SNAKEBOT_BUILD_COMMIT);
      // The MPI library snakebot was built against (slurm/lib.sh picks launcher flags from it).
      std::printf("MPI: %s\n", snakebot::MpiEnvironment::library_version().c_str());
      std::printf("ODE: %s\n", snakebot::ode_configuration().c_str());
      std::printf("pugixml: %d\n", PUGIXML_VERSION);
      std::printf("spdlog: %d.%d.%d\n", SPDLOG_VER_MAJOR, SPDLOG_VER_MINOR, SPDLOG_VER_PATCH);
      return 0;
    };
  });
}

}  // namespace snakebot::app
