# The one executable, `snakebot`, with a subcommand per task (app/cmd_*.cpp).
file(GLOB SNAKEBOT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(snakebot ${SNAKEBOT_APP_SOURCES})
target_link_libraries(snakebot PRIVATE snakebot_master snakebot_worker snakebot_report snakebot_mpi
  CLI11::CLI11 nlohmann_json::nlohmann_json)
# The installed data folder relative to the installed executable (app/install_paths.cpp).
file(RELATIVE_PATH snakebot_data_from_bin "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/snakebot")
target_compile_definitions(snakebot PRIVATE SNAKEBOT_VERSION="${PROJECT_VERSION}"
  SNAKEBOT_DATA_FROM_BIN="${snakebot_data_from_bin}")
snakebot_target_options(snakebot)
# The commit the executable is built from (`snakebot version`, an experiment folder's build.txt),
# looked up at every build.
set(snakebot_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.hpp)
add_custom_target(snakebot_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${snakebot_commit_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildCommit.cmake
  BYPRODUCTS ${snakebot_commit_header}
  COMMENT "snakebot: the build's git commit")
add_dependencies(snakebot snakebot_build_commit)
target_include_directories(snakebot PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
