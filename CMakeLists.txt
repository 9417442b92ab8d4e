cmake_minimum_required(VERSION 3.25)
project(snakebot VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SNAKEBOT_WERROR "Treat warnings in our own targets as errors (CI turns this on)" OFF)
option(SNAKEBOT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SNAKEBOT_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SNAKEBOT_BENCH "Build the benchmark programs (bench/)" ON)

include(GNUInstallDirs)
# Every dependency comes from the environment: Debian's packages, or a cluster's modules and
# prefixes (CMAKE_PREFIX_PATH, <Pkg>_DIR or <Pkg>_ROOT, MPI_HOME, PKG_CONFIG_PATH). Nothing is
# fetched. A missing one stops the configuration saying what it is and how to point CMake at it
# (cmake/SnakebotDeps.cmake; docs/slurm.md, "Building on a cluster").
include(cmake/SnakebotDeps.cmake)
snakebot_require_mpi()
snakebot_require_pkgconfig(ODE ode "ODE 0.16, double precision" libode-dev)
snakebot_require(Eigen3 "Eigen 3.3 or later (header-only)" libeigen3-dev 3.3 NO_MODULE)
snakebot_require(pugixml "pugixml" libpugixml-dev)
snakebot_require(spdlog "spdlog" libspdlog-dev)
snakebot_require(CLI11 "CLI11 (header-only)" libcli11-dev)
snakebot_require(tomlplusplus "toml++ (header-only)" libtomlplusplus-dev)
# summary.json (common/run/run_folder.cpp), `snakebot status --json` (app/cmd_status.cpp) and the
# replay page's data (report/replay_page.cpp).
snakebot_require(nlohmann_json "nlohmann-json 3.10 or later (header-only)" nlohmann-json3-dev 3.10)

include(cmake/SnakebotTarget.cmake)

add_subdirectory(common)
add_subdirectory(worker)
add_subdirectory(master)
add_subdirectory(report)
add_subdirectory(app)
if(SNAKEBOT_BENCH)
  add_subdirectory(bench)
endif()

# `cmake --install build --prefix DIR`: DIR/bin/snakebot, and in DIR/share/snakebot the configs (with
# the genome schema and the shipped genomes) and the Slurm scripts. An installed snakebot finds the
# configs there from any folder (app/install_paths.cpp); the Slurm scripts find snakebot through
# SNAKEBOT_HOME=DIR/share/snakebot (docs/slurm.md).
install(TARGETS snakebot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/snakebot/configs)
install(DIRECTORY slurm/ DESTINATION ${CMAKE_INSTALL_DATADIR}/snakebot/slurm USE_SOURCE_PERMISSIONS)

if(PROJECT_IS_TOP_LEVEL)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()
